// Split unit C simulation: random boundaries through the top against bilinear_split()
// (boundary_tb.h).
#include "boundary_tb.h"
#include "split_unit.h"

int main() {
  using namespace erp::hw;
  return erp::tb::check_boundary_top(
      "split_unit", split_unit,
      [](const Rgba16* src, WindowAxis sx, WindowAxis sy, int shift_x, int shift_y, Rgba16* dst,
         WindowAxis dx, WindowAxis dy) {
        bilinear_split(src, sx, sy, shift_x, shift_y, dst, dx, dy, kDefaultFormats);
      });
}
