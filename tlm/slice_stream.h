#pragma once
// What flows on the slice path: a slice in the render frame's row order (x fastest), from the
// fetcher to the distributor; a PE's share of it (its voxel columns, column by column), from
// the distributor to the PE's column banks.

#include <cstdint>
#include <vector>

namespace erp::tlm_model {

struct SliceStream {
  long long seq = 0;  // slices down the path since the first frame
  int index = 0;      // in processing order
  int z = 0;          // render-frame slice
  int nx = 0, ny = 0;
  int row0 = 0;                       // the first row (a strip's window starts past 0)
  std::vector<std::uint16_t> voxels;  // ny rows of nx
};

struct ColumnShare {
  int index = 0, z = 0;
  int columns = 0, rows = 0;          // the PE's voxel columns x = p, p + P, ..., each `rows` long
  int row0 = 0;                       // from row row0 of the slice
  std::vector<std::uint16_t> voxels;  // column-major
};

}  // namespace erp::tlm_model
