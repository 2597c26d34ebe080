#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "reference/scene.h"

namespace erp::app {

// Command-line text for a scene, parsed into a SceneRequest once CLI11 is done, so every
// malformed value gets a message that names its option.
struct SceneOptions {
  std::string volume, phantom, dims, type = "uint8", endian = "little", spacing, window;
  std::string eye, look_at, up, fov, size = "512x512", tf, crop, view;

  void add_to(CLI::App& command);
  SceneRequest request() const;
  // load_scene(request()), with its note on the view (if any) on stderr.
  Scene load() const;
};

// Parses "X,Y,Z" (three finite numbers); throws InputError naming `option`.
Vec3 parse_vec3(const std::string& text, const std::string& option);

}  // namespace erp::app
