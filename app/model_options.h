#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "erp/formats.h"
#include "erp/pipeline.h"
#include "reference/frame.h"

namespace erp::app {

// The options every model takes: method, order, shading, a constraints folder read at run time
// and fixed-point width overrides.
struct ModelOptions {
  std::string method = "er", order = "b2f", shading = "phong", warp_filter = "footprint", bits,
              constraints;

  void add_to(CLI::App& command);
  RenderOptions render_options() const;  // throws InputError for a bad value
  // The widths: constraints/formats.json as built, or --constraints DIR's, then --bits.
  hw::Formats formats() const;
  // The design point: constraints/pipeline.json as built, or --constraints DIR's.
  hw::PipelineParams pipeline() const;
};

// --sections S|auto and --sram-budget-mbit B, for the commands that run the structural model.
struct SectionOptions {
  std::string sections;
  double sram_budget_mbit = 0;

  void add_to(CLI::App& command);
  // Onto the design point; throws InputError for a bad value.
  void apply(hw::PipelineParams& params) const;
};

// Writes the image, the optional baseplane image and the optional JSON, each complete or not
// at all; a failure removes the files already written.
void write_frame_outputs(const Frame& frame, const std::string& image, const std::string& baseplane,
                         const std::string& json_path, const nlohmann::json& json);

}  // namespace erp::app
