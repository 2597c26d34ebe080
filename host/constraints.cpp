#include "host/constraints.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "host/registers.h"
#include "reference/error.h"

namespace erp::host {
namespace {

nlohmann::json parse_object(const std::string& text, const std::string& what, const char* key) {
  nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw InputError(what + " is not valid JSON");
  if (!doc.is_object() || !doc.contains(key) || !doc[key].is_object()) {
    throw InputError(what + " has no \"" + std::string(key) + "\" object");
  }
  return doc[key];
}

// The number at entries[name][key], or an error naming it.
double number_at(const nlohmann::json& entries, const char* name, const char* key,
                 const std::string& what) {
  const std::string where = what + ": " + name;
  if (!entries.contains(name) || !entries[name].is_object())
    throw InputError(where + " is missing");
  const nlohmann::json& entry = entries[name];
  if (!entry.contains(key) || !entry[key].is_number()) {
    throw InputError(where + " has no numeric \"" + std::string(key) + "\"");
  }
  const double v = entry[key].get<double>();
  if (!std::isfinite(v)) throw InputError(where + " is not finite");
  return v;
}

std::string text_of(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string read_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError("cannot read '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

hw::Formats parse_formats(const std::string& text, const std::string& what) {
  const nlohmann::json entries = parse_object(text, what, "formats");
  hw::Formats f = hw::kDefaultFormats;
  for (const hw::FormatField& field : hw::kFormatFields) {
    const double v = number_at(entries, field.name, "default", what);
    if (v != std::floor(v) || v < field.min || v > field.max) {
      throw InputError(what + ": " + field.name + " = " + text_of(v) +
                       " is not a whole number in [" + std::to_string(field.min) + ", " +
                       std::to_string(field.max) + "]");
    }
    f.*(field.member) = static_cast<int>(v);
  }
  try {
    check_formats(f);
  } catch (const InputError& e) {
    throw InputError(what + ": " + e.what());
  }
  return f;
}

hw::PipelineParams parse_pipeline(const std::string& text, const std::string& what) {
  const nlohmann::json entries = parse_object(text, what, "parameters");
  hw::PipelineParams p = hw::kDefaultPipeline;
  for (const hw::PipelineParamsField& field : hw::kPipelineParamsFields) {
    const double v = number_at(entries, field.name, "value", what);
    if (v < field.min || v > field.max || (field.integer && v != std::floor(v))) {
      throw InputError(what + ": " + field.name + " = " + text_of(v) + " is not " +
                       (field.integer ? "a whole number " : "") + "in [" + text_of(field.min) +
                       ", " + text_of(field.max) + "]");
    }
    p.*(field.member) = v;
  }
  return p;
}

Constraints read_constraints(const std::string& dir) {
  Constraints c;
  const std::string formats = dir + "/formats.json", pipeline = dir + "/pipeline.json";
  c.formats = parse_formats(read_file(formats), formats);
  c.pipeline = parse_pipeline(read_file(pipeline), pipeline);
  return c;
}

}  // namespace erp::host
