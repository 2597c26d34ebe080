#include "tlm/volume_layout.h"

namespace erp::tlm_model {

VolumeLayout::VolumeLayout(const std::array<int, 3>& dims, DramLayout layout, int brick,
                           int voxel_bytes)
    : dims_(dims), layout_(layout), brick_(brick), voxel_bytes_(voxel_bytes) {
  for (int a = 0; a < 3; ++a) bricks_[a] = (dims_[a] + brick_ - 1) / brick_;
}

std::uint64_t VolumeLayout::bytes() const {
  if (layout_ == DramLayout::kLinear) {
    return static_cast<std::uint64_t>(dims_[0]) * dims_[1] * dims_[2] * voxel_bytes_;
  }
  return static_cast<std::uint64_t>(bricks_[0]) * bricks_[1] * bricks_[2] * brick_voxels() *
         voxel_bytes_;
}

}  // namespace erp::tlm_model
