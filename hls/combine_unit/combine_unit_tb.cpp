// Combine unit C simulation: random boundaries (boundary_tb.h), the front part random too,
// against bartlett_merge() of the back part with the front part composited over it, ray by
// ray as FrameEngine::finish does.
#include "boundary_tb.h"
#include "combine_unit.h"

int main() {
  using namespace erp::hw;
  std::vector<Rgba16> front;  // the front part of the boundary being checked
  auto fill_front = [&](std::size_t n) {
    front.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto v = static_cast<std::uint32_t>((k * 2654435761u) & 0xffffu);
      front[k] = {v, v ^ 0x5555u, v >> 1, (v * 7u) & 0xffffu};
    }
  };
  auto top = [&](int sxf, int sxc, int syf, int syc, int dxf, int dxc, int dyf, int dyc,
                 int shift_x, int shift_y, hls::stream<Rgba16>& behind, hls::stream<Rgba16>& out) {
    fill_front(static_cast<std::size_t>(dxc) * dyc);
    hls::stream<Rgba16> parts("front");
    for (const Rgba16& r : front) parts.write(r);
    combine_unit(sxf, sxc, syf, syc, dxf, dxc, dyf, dyc, shift_x, shift_y, behind, parts, out);
  };
  auto golden = [&](const Rgba16* src, WindowAxis sx, WindowAxis sy, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dx, WindowAxis dy) {
    bartlett_merge(src, sx, sy, shift_x, shift_y, dst, dx, dy, kDefaultFormats);
    fill_front(static_cast<std::size_t>(dx.count) * dy.count);
    for (std::size_t k = 0; k < front.size(); ++k) {
      dst[k] = composite_b2f(dst[k], front[k], kDefaultFormats);
    }
  };
  return erp::tb::check_boundary_top("combine_unit", top, golden);
}
