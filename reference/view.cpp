#include "reference/view.h"

#include <cmath>
#include <string>

#include "reference/error.h"

namespace erp {

Vec3 Camera::pixel_direction(double px, double py) const {
  const double half_h = 0.5 * height;
  const double a = (px + 0.5 - 0.5 * width) / half_h * tan_half_fov;
  const double b = (py + 0.5 - half_h) / half_h * tan_half_fov;
  return forward + a * right + b * down;
}

Camera make_camera(const ViewSpec& view) {
  if (!(view.fov_deg > 0 && view.fov_deg < 180)) {
    throw InputError("field of view " + std::to_string(view.fov_deg) +
                     " degrees is outside (0, 180)");
  }
  if (view.width < 1 || view.height < 1 || view.width > 16384 || view.height > 16384) {
    throw InputError("image size " + std::to_string(view.width) + "x" +
                     std::to_string(view.height) + " is outside 1x1 .. 16384x16384");
  }
  const Vec3 f = view.look_at - view.eye;
  if (!(norm(f) > 1e-9) || !std::isfinite(norm(f))) {
    throw InputError("look-at point coincides with the eye (or is not finite)");
  }
  Camera cam;
  cam.eye = view.eye;
  cam.forward = normalized(f);
  const Vec3 up = view.up;
  const Vec3 r = cross(cam.forward, up);
  if (!(norm(up) > 1e-12) || !(norm(r) > 1e-9 * norm(up))) {
    throw InputError("up vector is zero or parallel to the view direction");
  }
  cam.right = normalized(r);
  // With forward x up = right and y down the screen, down = forward x right... (right-handed).
  cam.down = cross(cam.forward, cam.right);
  if (view.mirrored) cam.right = -1.0 * cam.right;
  cam.tan_half_fov = std::tan(0.5 * view.fov_deg * M_PI / 180.0);
  cam.width = view.width;
  cam.height = view.height;
  return cam;
}

}  // namespace erp
