#pragma once
// The plots are drawn by matplotlib scripts under scripts/ (Debian's python3-matplotlib).

#include <string>
#include <vector>

namespace erp::app {

// Runs scripts/<script> with `args` under Debian's /usr/bin/python3, its stderr in
// `log_dir`/plots.log (removed on success). Throws InputError with the script's last line.
void run_plot_script(const std::string& script, const std::vector<std::string>& args,
                     const std::string& log_dir);

}  // namespace erp::app
