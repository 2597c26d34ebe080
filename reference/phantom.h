#pragma once

#include <array>
#include <string>

#include "reference/vec3.h"
#include "reference/volume.h"

namespace erp {

// Stored values of the phantoms (uint8 scale); the "checker" transfer function keys on them.
constexpr float kPhantomFloorValue = 110;  // blue floor cubes
constexpr float kPhantomWallValue = 250;   // white wall cubes

// `checker[:N[:CUBE]]`: the paper's test scene. A floor (high y, the bottom of the default view)
// of blue cubes and left (low x) and rear (high z) walls of white cubes; each plane is one cube
// thick and its CUBE^3 cubes alternate with empty cells in a checkerboard. Defaults 256 and 5.
//
// `grid[:N[:PITCH]]`: the same three planes made of one-voxel lines every PITCH voxels (default
// 3), a pattern near the Nyquist limit that shows aliasing at once.
//
// Throws InputError for an unknown name or out-of-range parameters.
Volume make_phantom(const std::string& spec);

// The view the paper uses for a phantom of size n: eye (n/2, n/2, -n/4), 127 degrees.
struct PaperView {
  Vec3 eye, look_at, up;
  double fov_deg;
};
PaperView paper_view(int n);
// The same for a box of `dims` voxels: the eye a quarter of the depth before the -z face, on the
// axis through the centre.
PaperView paper_view(const std::array<int, 3>& dims);

}  // namespace erp
