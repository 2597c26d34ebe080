#include "reference/scene.h"

#include <algorithm>

#include "reference/error.h"
#include "reference/phantom.h"

namespace erp {

Scene load_scene(const SceneRequest& req) {
  if (req.volume_path.empty() == req.phantom.empty()) {
    throw InputError("give exactly one of --volume FILE and --phantom SPEC");
  }
  if (!req.phantom.empty() && req.raw.dims) {
    throw InputError("--dims describes a raw --volume file, not a phantom");
  }
  Scene s;
  s.is_phantom = !req.phantom.empty();
  s.source = s.is_phantom ? req.phantom : req.volume_path;
  bool int16 = false;
  if (s.is_phantom) {
    s.volume = make_phantom(req.phantom);
  } else {
    s.volume = load_volume(req.volume_path, req.raw);
    int16 = req.raw.dims ? req.raw.type == VoxelType::kInt16 : s.volume.natural_range[0] < 0;
  }
  if (req.crop) {
    const auto& c = *req.crop;
    s.volume = crop_volume(s.volume, {c[0], c[1], c[2]}, {c[3], c[4], c[5]});
  }
  s.window =
      req.window ? *req.window : Window{s.volume.natural_range[0], s.volume.natural_range[1]};
  s.tf = !req.tf.empty() ? req.tf : (s.is_phantom ? "checker" : (int16 ? "ct" : "mri"));

  const Volume& v = s.volume;
  Vec3 centre, extent;
  for (int a = 0; a < 3; ++a) {
    extent[a] = (v.dims[a] - 1) * v.spacing[a];
    centre[a] = 0.5 * extent[a];
  }
  ViewSpec& view = s.view;
  if (s.is_phantom) {
    const PaperView paper = paper_view(v.dims[0]);
    view.eye = paper.eye, view.look_at = paper.look_at, view.up = paper.up;
    view.fov_deg = paper.fov_deg;
  } else {
    const double size = std::max({extent.x, extent.y, extent.z});
    view.eye = {centre.x, centre.y, -size};
    view.look_at = centre;
    view.up = {0, -1, 0};
    view.fov_deg = 60;
  }
  if (req.eye) view.eye = *req.eye;
  if (req.look_at) view.look_at = *req.look_at;
  if (req.up) view.up = *req.up;
  if (req.fov_deg) view.fov_deg = *req.fov_deg;
  view.width = req.width;
  view.height = req.height;
  return s;
}

}  // namespace erp
