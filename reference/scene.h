#pragma once

#include <optional>
#include <string>

#include "reference/anatomy.h"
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
  std::optional<Side> side;  // --view: the side the eye looks from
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
  std::string view_note;  // for the user, when the view could not follow the file's orientation
};

// Loads the volume (or builds the phantom) and fills the defaults. The view: for a phantom the
// paper's (eye a quarter of the depth before the -z face, 127 degrees), or with a side the same
// distance from the centre on that side; for a file an eye one volume size outside it, looking
// at the centre with a 60 degree field of view, from the patient's anterior (superior up) where
// the file records its orientation, else from -z and a note saying so. A side places the eye by
// the patient's axes (patient_axes). An explicit eye takes the up vector -y unless one is given.
// The window defaults to the volume's natural range; the transfer function to "checker" for
// phantoms, "ct" for int16 data and "mri" otherwise.
Scene load_scene(const SceneRequest& request);

}  // namespace erp
