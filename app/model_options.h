#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "erp/formats.h"
#include "reference/frame.h"

namespace erp::app {

// The options every model takes: method, order, shading and fixed-point width overrides.
struct ModelOptions {
  std::string method = "er", order = "b2f", shading = "phong", bits;

  void add_to(CLI::App& command);
  RenderOptions render_options() const;  // throws InputError for a bad value
  hw::Formats formats() const;
};

// Writes the image, the optional baseplane image and the optional JSON, each complete or not
// at all; a failure removes the files already written.
void write_frame_outputs(const Frame& frame, const std::string& image, const std::string& baseplane,
                         const std::string& json_path, const nlohmann::json& json);

}  // namespace erp::app
