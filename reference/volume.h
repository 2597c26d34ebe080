#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reference/large_pages.h"
#include "reference/vec3.h"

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

// Where a volume lies in the patient, as its file records it: the RAS (right, anterior,
// superior) displacement in millimetres of one voxel step along each index axis, and the header
// field it was read from ("sform", "qform", "space directions"). The origin is left out: a view
// needs directions only.
struct Orientation {
  std::array<Vec3, 3> ras_per_index;
  std::string source;
};

// A scalar volume in index space, as stored: voxel (x, y, z) sits at physical position
// index * spacing and holds a code of `type` (this machine's byte order); its calibrated value
// is code * slope + intercept (a NIfTI file's scl_slope and scl_inter, else 1 and 0).
// `natural_range` is what --window defaults to: the type's full range, or a calibrated range
// the file declares. Kept in the stored type: a 256^3 uint8 volume is 16 MiB, not 64.
struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  VoxelType type = VoxelType::kUint8;
  LargeVector<std::uint8_t> bytes;  // voxel_count() * voxel_bytes(type); x fastest, then y, z
  float slope = 1, intercept = 0;
  std::array<double, 2> natural_range{0, 255};
  std::optional<Orientation> orientation;  // none for phantoms, raw files and bare headers

  std::size_t voxel_count() const { return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]; }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x;
  }
  // Zeroed storage for `dims` of `t`.
  void allocate(VoxelType t);
  int code(std::size_t i) const {
    switch (type) {
      case VoxelType::kUint8:
        return bytes[i];
      case VoxelType::kUint16:
        return reinterpret_cast<const std::uint16_t*>(bytes.data())[i];
      case VoxelType::kInt16:
        return reinterpret_cast<const std::int16_t*>(bytes.data())[i];
    }
    return 0;
  }
  void set_code(std::size_t i, int c);
  float value(std::size_t i) const { return static_cast<float>(code(i)) * slope + intercept; }
  float at(int x, int y, int z) const { return value(index(x, y, z)); }
};

std::size_t voxel_bytes(VoxelType type);
// Codes of a type run from code_min to code_max; a per-code table is indexed code - code_min.
int code_min(VoxelType type);
int code_max(VoxelType type);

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

// The normalised intensity [0,1] the transfer function sees for a calibrated value.
inline float windowed(float value, Window window) {
  const double t = (value - window.lo) / (window.hi - window.lo);
  return static_cast<float>(t < 0 ? 0 : (t > 1 ? 1 : t));
}

// windowed() of every code of the volume's type, indexed code - code_min(type): what a voxel
// means to the renderer, looked up instead of computed per voxel.
std::vector<float> window_table(const Volume& volume, Window window);

}  // namespace erp
