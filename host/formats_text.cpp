#include "host/formats_text.h"

#include <sstream>

#include "host/registers.h"
#include "reference/error.h"

namespace erp::host {

hw::Formats parse_format_overrides(const std::string& text, hw::Formats formats) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const hw::FormatField* field = nullptr;
    for (const hw::FormatField& f : hw::kFormatFields) {
      if (name == f.name) field = &f;
    }
    if (eq == std::string::npos || field == nullptr) {
      std::string names;
      for (const hw::FormatField& f : hw::kFormatFields) names += std::string(" ") + f.name;
      throw InputError("--bits '" + item + "': expected NAME=BITS with NAME one of" + names);
    }
    std::size_t used = 0;
    int bits = 0;
    try {
      bits = std::stoi(item.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() - eq - 1) {
      throw InputError("--bits '" + item + "': '" + item.substr(eq + 1) + "' is not a number");
    }
    formats.*(field->member) = bits;
  }
  check_formats(formats);
  return formats;
}

nlohmann::json formats_json(const hw::Formats& formats) {
  nlohmann::json j;
  for (const hw::FormatField& f : hw::kFormatFields) j[f.name] = formats.*(f.member);
  return j;
}

}  // namespace erp::host
