#pragma once

#include <optional>
#include <string>

#include "reference/view.h"
#include "reference/volume.h"
#include "reference/volume_io.h"

namespace erp {

// What the user asked to render, before defaults are filled in.
struct SceneRequest {
  std::string volume_path;  // a file, or empty
  std::string phantom;      // a phantom spec, or empty
  RawLayout raw;
  std::optional<std::array<int, 6>> crop;  // first voxel x, y, z, then size x, y, z
  std::optional<Window> window;
  std::optional<Vec3> eye, look_at, up;
  std::optional<double> fov_deg;
  int width = 512, height = 512;
  std::string tf;  // empty: the preset that suits the input
};

// A loaded volume with the view and transfer function resolved.
struct Scene {
  Volume volume;
  std::string source;  // file path or phantom spec
  bool is_phantom = false;
  Window window;
  ViewSpec view;
  std::string tf;
};

// Loads the volume (or builds the phantom) and fills the defaults: for a phantom the paper's
// view, for a file an eye one volume size in front of the -z face looking at the centre with a
// 60 degree field of view; the window defaults to the volume's natural range; the transfer
// function to "checker" for phantoms, "ct" for int16 data and "mri" otherwise.
Scene load_scene(const SceneRequest& request);

}  // namespace erp
