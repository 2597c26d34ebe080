#include "reference/volume.h"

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
  c.values.resize(c.voxel_count());
  for (int z = 0; z < size[2]; ++z) {
    for (int y = 0; y < size[1]; ++y) {
      for (int x = 0; x < size[0]; ++x)
        c.values[c.index(x, y, z)] = v.at(first[0] + x, first[1] + y, first[2] + z);
    }
  }
  return c;
}

}  // namespace erp
