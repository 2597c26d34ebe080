#include "app/plot_script.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "reference/error.h"

namespace erp::app {

void run_plot_script(const std::string& script, const std::vector<std::string>& args,
                     const std::string& log_dir) {
  const std::string log = log_dir + "/plots.log";
  // Debian's own interpreter, which has Debian's matplotlib (a python3 earlier on PATH may not).
  std::string command = "/usr/bin/python3 '" ERP_SCRIPTS_DIR "/" + script + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " 2>'" + log + "'";
  if (std::system(command.c_str()) != 0) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line)) {
      if (!line.empty()) last = line;
    }
    std::filesystem::remove(log);
    throw InputError("scripts/" + script + " failed (" + last +
                     "); it needs python3-matplotlib: run scripts/setup.sh");
  }
  std::filesystem::remove(log);
}

}  // namespace erp::app
