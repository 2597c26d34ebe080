#include "reference/volume.h"

#include <algorithm>

#include "reference/error.h"

namespace erp {

VoxelType parse_voxel_type(const std::string& name) {
  if (name == "uint8") return VoxelType::kUint8;
  if (name == "uint16") return VoxelType::kUint16;
  if (name == "int16") return VoxelType::kInt16;
  throw InputError("unknown voxel type '" + name + "' (expected uint8, uint16 or int16)");
}

std::string voxel_type_name(VoxelType type) {
  switch (type) {
    case VoxelType::kUint8:
      return "uint8";
    case VoxelType::kUint16:
      return "uint16";
    case VoxelType::kInt16:
      return "int16";
  }
  return "unknown";
}

std::size_t voxel_bytes(VoxelType type) { return type == VoxelType::kUint8 ? 1 : 2; }
int code_min(VoxelType type) { return type == VoxelType::kInt16 ? -32768 : 0; }
int code_max(VoxelType type) {
  return type == VoxelType::kUint8 ? 255 : (type == VoxelType::kUint16 ? 65535 : 32767);
}

void Volume::allocate(VoxelType t) {
  type = t;
  bytes.assign(voxel_count() * voxel_bytes(t), 0);
}

void Volume::set_code(std::size_t i, int c) {
  switch (type) {
    case VoxelType::kUint8:
      bytes[i] = static_cast<std::uint8_t>(c);
      break;
    case VoxelType::kUint16:
      reinterpret_cast<std::uint16_t*>(bytes.data())[i] = static_cast<std::uint16_t>(c);
      break;
    case VoxelType::kInt16:
      reinterpret_cast<std::int16_t*>(bytes.data())[i] = static_cast<std::int16_t>(c);
      break;
  }
}

std::vector<float> window_table(const Volume& volume, Window window) {
  const int lo = code_min(volume.type), hi = code_max(volume.type);
  std::vector<float> table(static_cast<std::size_t>(hi - lo + 1));
  for (int c = lo; c <= hi; ++c) {
    table[static_cast<std::size_t>(c - lo)] =
        windowed(static_cast<float>(c) * volume.slope + volume.intercept, window);
  }
  return table;
}

void check_dims(const std::array<long long, 3>& dims, const std::string& what,
                std::size_t max_voxels) {
  long double count = 1;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 2 || dims[a] > kMaxAxisVoxels) {
      throw InputError(what + ": dimension " + std::to_string(dims[a]) + " along axis " +
                       std::to_string(a) + " is outside [2, " + std::to_string(kMaxAxisVoxels) +
                       "]");
    }
    count *= static_cast<long double>(dims[a]);
  }
  if (count > static_cast<long double>(max_voxels)) {
    throw InputError(what + ": " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                     std::to_string(dims[2]) + " voxels exceeds the limit of " +
                     std::to_string(max_voxels));
  }
}

void check_window(Window window) {
  if (!(window.hi > window.lo)) {
    throw InputError("window " + std::to_string(window.lo) + "," + std::to_string(window.hi) +
                     " is empty (HI must exceed LO)");
  }
}

Volume crop_volume(const Volume& v, const std::array<int, 3>& first,
                   const std::array<int, 3>& size) {
  for (int a = 0; a < 3; ++a) {
    if (size[a] < 2 || first[a] < 0 || first[a] + static_cast<long long>(size[a]) > v.dims[a]) {
      throw InputError("--crop: voxels " + std::to_string(first[a]) + " to " +
                       std::to_string(static_cast<long long>(first[a]) + size[a] - 1) +
                       " along axis " + "xyz"[a] + " leave the volume (" +
                       std::to_string(v.dims[a]) + " voxels) or span fewer than 2");
    }
  }
  Volume c;
  c.dims = size;
  c.spacing = v.spacing;
  c.natural_range = v.natural_range;
  c.slope = v.slope, c.intercept = v.intercept;
  c.orientation = v.orientation;
  c.allocate(v.type);
  const std::size_t b = voxel_bytes(v.type), row = static_cast<std::size_t>(size[0]) * b;
  for (int z = 0; z < size[2]; ++z) {
    for (int y = 0; y < size[1]; ++y) {
      std::copy_n(&v.bytes[v.index(first[0], first[1] + y, first[2] + z) * b], row,
                  &c.bytes[c.index(0, y, z) * b]);
    }
  }
  return c;
}

}  // namespace erp
