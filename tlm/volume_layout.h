#pragma once
// Where each voxel of the index-space volume lies in DRAM (rule 6): uploaded once in one layout
// for every view, linear (x fastest, then y, then z) or bricked (bricks of B^3 voxels, x fastest
// inside a brick, bricks x fastest; the volume padded to whole bricks).

#include <array>
#include <cstdint>

#include "tlm/design_point.h"

namespace erp::tlm_model {

class VolumeLayout {
 public:
  VolumeLayout(const std::array<int, 3>& dims, DramLayout layout, int brick, int voxel_bytes);

  std::uint64_t address(int i, int j, int k) const {
    if (layout_ == DramLayout::kLinear) {
      return ((static_cast<std::uint64_t>(k) * dims_[1] + j) * dims_[0] + i) * voxel_bytes_;
    }
    const std::uint64_t b = brick_index(i / brick_, j / brick_, k / brick_);
    const std::uint64_t inside =
        (static_cast<std::uint64_t>(k % brick_) * brick_ + j % brick_) * brick_ + i % brick_;
    return (b * brick_voxels() + inside) * voxel_bytes_;
  }
  std::uint64_t brick_index(int bi, int bj, int bk) const {
    return (static_cast<std::uint64_t>(bk) * bricks_[1] + bj) * bricks_[0] + bi;
  }
  std::uint64_t brick_voxels() const {
    return static_cast<std::uint64_t>(brick_) * brick_ * brick_;
  }
  std::uint64_t bytes() const;  // the volume's DRAM footprint, padding included
  DramLayout layout() const { return layout_; }
  int brick() const { return brick_; }
  const std::array<int, 3>& dims() const { return dims_; }
  const std::array<int, 3>& bricks() const { return bricks_; }
  int voxel_bytes() const { return voxel_bytes_; }

 private:
  std::array<int, 3> dims_, bricks_;
  DramLayout layout_;
  int brick_, voxel_bytes_;
};

}  // namespace erp::tlm_model
