// Merge unit C simulation: random boundaries through the top against bartlett_merge()
// (boundary_tb.h).
#include "boundary_tb.h"
#include "merge_unit.h"

int main() {
  using namespace erp::hw;
  return erp::tb::check_boundary_top(
      "merge_unit", merge_unit,
      [](const Rgba16* src, WindowAxis sx, WindowAxis sy, int shift_x, int shift_y, Rgba16* dst,
         WindowAxis dx, WindowAxis dy) {
        bartlett_merge(src, sx, sy, shift_x, shift_y, dst, dx, dy, kDefaultFormats);
      });
}
