#pragma once

#include "reference/vec3.h"

namespace erp {

// A pinhole camera in physical units (voxel index times spacing). The image's y axis points
// down the screen; `up` need not be orthogonal to the view direction, only not parallel to it.
// `fov_deg` is the vertical field of view.
struct ViewSpec {
  Vec3 eye{0, 0, 0};
  Vec3 look_at{0, 0, 1};
  Vec3 up{0, -1, 0};
  double fov_deg = 60;
  int width = 512;
  int height = 512;
  // Image x along up x forward instead of forward x up: for a volume whose index space is a
  // mirror image of the patient, so its anatomical views are not shown mirrored.
  bool mirrored = false;
};

// Orthonormal camera basis derived from a ViewSpec; throws InputError for a degenerate view
// (eye at the look-at point, up parallel to the view direction, fov outside (0, 180), image
// size outside [1, 16384]).
struct Camera {
  Vec3 eye;
  Vec3 forward, right, down;  // physical directions, unit length
  double tan_half_fov = 0;
  int width = 0, height = 0;

  // Direction (not normalised) through the centre of pixel (px, py): forward + a*right + b*down.
  Vec3 pixel_direction(double px, double py) const;
};

Camera make_camera(const ViewSpec& view);

}  // namespace erp
