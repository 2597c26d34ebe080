#include "reference/anatomy.h"

#include "reference/error.h"

namespace erp {
namespace {

constexpr const char* kSideNames[] = {"anterior", "posterior", "left",
                                      "right",    "superior",  "inferior"};

// The inverse of the 3x3 matrix with these columns, applied to `v`: v's coordinates in that
// basis (Cramer's rule; the loaders refuse a singular orientation).
Vec3 solve(const std::array<Vec3, 3>& columns, Vec3 v) {
  const Vec3 &a = columns[0], &b = columns[1], &c = columns[2];
  const double det = dot(a, cross(b, c));
  return {dot(v, cross(b, c)) / det, dot(a, cross(v, c)) / det, dot(a, cross(b, v)) / det};
}

}  // namespace

Side parse_side(const std::string& name) {
  for (int s = 0; s < 6; ++s) {
    if (name == kSideNames[s]) return static_cast<Side>(s);
  }
  throw InputError("--view '" + name +
                   "' must be anterior, posterior, left, right, superior or inferior");
}

const char* side_name(Side side) { return kSideNames[static_cast<int>(side)]; }

PatientAxes patient_axes(const Volume& volume) {
  PatientAxes axes;
  if (!volume.orientation) {
    axes.right = {-1, 0, 0};
    axes.anterior = {0, 0, -1};
    axes.superior = {0, -1, 0};
    return axes;
  }
  // A physical index position p = index * spacing lies at RAS = M * (p / spacing), M's columns
  // the orientation's per-index steps; a RAS direction d is p-direction spacing * M^-1 d.
  const auto& m = volume.orientation->ras_per_index;
  const auto to_physical = [&](Vec3 ras) {
    Vec3 index = solve(m, ras);
    for (int a = 0; a < 3; ++a) index[a] *= volume.spacing[a];
    return normalized(index);
  };
  axes.right = to_physical({1, 0, 0});
  axes.anterior = to_physical({0, 1, 0});
  axes.superior = to_physical({0, 0, 1});
  axes.mirrored = dot(m[0], cross(m[1], m[2])) < 0;
  return axes;
}

SideView side_view(const PatientAxes& axes, Side side) {
  const Vec3 back = -1.0 * axes.anterior, left = -1.0 * axes.right, down = -1.0 * axes.superior;
  switch (side) {
    case Side::kAnterior:
      return {axes.anterior, axes.superior};
    case Side::kPosterior:
      return {back, axes.superior};
    case Side::kLeft:
      return {left, axes.superior};
    case Side::kRight:
      return {axes.right, axes.superior};
    case Side::kSuperior:
      return {axes.superior, axes.anterior};
    case Side::kInferior:
      return {down, axes.anterior};
  }
  return {axes.anterior, axes.superior};
}

}  // namespace erp
