#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace erp {

enum class VoxelType { kUint8, kUint16, kInt16 };

VoxelType parse_voxel_type(const std::string& name);
std::string voxel_type_name(VoxelType type);

// Largest volume erp accepts: each axis and the voxel count. Beyond this a header is taken to be
// corrupt rather than a real scan (and the allocation would not fit this class of machine).
constexpr int kMaxAxisVoxels = 8192;
constexpr std::size_t kMaxVoxels = std::size_t{1} << 30;

// Checks dimensions against the sane limits above; throws InputError naming the problem.
void check_dims(const std::array<long long, 3>& dims, const std::string& what,
                std::size_t max_voxels = kMaxVoxels);

// A scalar volume in index space: voxel (x, y, z) sits at physical position index * spacing.
// Values are the stored (calibrated) numbers as float; `natural_range` is what --window defaults
// to: the type's full range, or a calibrated range the file declares.
struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::vector<float> values;  // x fastest, then y, then z
  std::array<double, 2> natural_range{0, 255};

  std::size_t voxel_count() const { return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]; }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x;
  }
  float at(int x, int y, int z) const { return values[index(x, y, z)]; }
};

// The sub-volume of `size` voxels from voxel `first`, spacing and natural range kept. Throws
// InputError if it leaves the volume or is smaller than 2 voxels along an axis.
Volume crop_volume(const Volume& v, const std::array<int, 3>& first,
                   const std::array<int, 3>& size);

// Intensity window: stored value lo maps to 0, hi to 1, clamped outside.
struct Window {
  double lo = 0, hi = 1;
};

// Throws InputError for an empty window (HI not above LO).
void check_window(Window window);

// The normalised intensity [0,1] the transfer function sees for a stored value.
inline float windowed(float value, Window window) {
  const double t = (value - window.lo) / (window.hi - window.lo);
  return static_cast<float>(t < 0 ? 0 : (t > 1 ? 1 : t));
}

}  // namespace erp
