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

  if (req.side && (req.eye || req.look_at || req.up)) {
    throw InputError("--view places the eye, look-at point and up vector; give it or those");
  }
  const Volume& v = s.volume;
  Vec3 centre, extent;
  for (int a = 0; a < 3; ++a) {
    extent[a] = (v.dims[a] - 1) * v.spacing[a];
    centre[a] = 0.5 * extent[a];
  }
  const PatientAxes axes = patient_axes(v);
  const SideView side = side_view(axes, req.side.value_or(Side::kAnterior));
  ViewSpec& view = s.view;
  if (s.is_phantom) {
    // The paper's view is the anterior one; another side keeps its distance from the centre.
    const PaperView paper = paper_view(v.dims);
    const double distance = norm(paper.eye - paper.look_at);
    view.look_at = paper.look_at;
    view.eye = paper.look_at + distance * side.toward_eye;
    view.up = side.up;
    view.fov_deg = paper.fov_deg;
  } else {
    if (!v.orientation) {
      s.view_note = "'" + s.source +
                    "' records no orientation (sform, qform or space directions): viewed by its "
                    "axes, -z as anterior and -y as superior";
    }
    // One volume size beyond the volume's farthest corner on that side.
    double reach = 0;
    for (int corner = 0; corner < 8; ++corner) {
      Vec3 offset;
      for (int a = 0; a < 3; ++a) offset[a] = ((corner >> a & 1) ? 0.5 : -0.5) * extent[a];
      reach = std::max(reach, dot(offset, side.toward_eye));
    }
    const double size = std::max({extent.x, extent.y, extent.z});
    view.look_at = centre;
    view.eye = centre + (reach + size) * side.toward_eye;
    view.up = side.up;
    view.fov_deg = 60;
    view.mirrored = axes.mirrored;
  }
  // A view given in the index frame is the user's own: not mirrored, and with an eye of its own
  // up defaults to -y, as it did before orientations were read.
  if (req.eye || req.look_at || req.up) view.mirrored = false;
  if (req.eye) view.up = {0, -1, 0};
  if (req.eye) view.eye = *req.eye;
  if (req.look_at) view.look_at = *req.look_at;
  if (req.up) view.up = *req.up;
  if (req.fov_deg) view.fov_deg = *req.fov_deg;
  view.width = req.width;
  view.height = req.height;
  return s;
}

}  // namespace erp
