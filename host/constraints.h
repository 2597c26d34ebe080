#pragma once
// constraints/formats.json and constraints/pipeline.json read at run time (`--constraints DIR`),
// so a design point can be tried without a rebuild. The build's defaults come from the same
// files through generated headers; the run-time reader applies the ranges those headers carry.

#include <string>

#include "erp/formats.h"
#include "erp/pipeline.h"

namespace erp::host {

struct Constraints {
  hw::Formats formats = hw::kDefaultFormats;
  hw::PipelineParams pipeline = hw::kDefaultPipeline;
};

// {"formats": {name: {"default": bits, ...}}}: every width present, a whole number within the
// range of erp/formats.h. Throws InputError naming the file and the problem.
hw::Formats parse_formats(const std::string& text, const std::string& what);
// {"parameters": {name: {"value": v, ...}}}: every parameter present, finite, within its range
// and whole where it must be.
hw::PipelineParams parse_pipeline(const std::string& text, const std::string& what);

// DIR/formats.json and DIR/pipeline.json.
Constraints read_constraints(const std::string& dir);

}  // namespace erp::host
