// Ray stepper C simulation: the streamed positions equal the closed form of the registers
// (start + n * step + k * spacing, in 128-bit integers) bit for bit, and stay within half a
// weight step of the exact real-valued ray positions over whole regions.
#include <cmath>

#include "erp_tb.h"
#include "ray_stepper.h"

using namespace erp::hw;

int main() {
  erp::tb::Bench bench("ray_stepper");
  const Formats& f = kDefaultFormats;
  double worst_drift = 0;
  for (int trial = 0; trial < 120; ++trial) {
    // A random region: eye coordinate, eye distance, lattice offset and window, first slice.
    const int voxels = static_cast<int>(bench.uniform(8, 512));
    const double eye = bench.real(-2.0 * voxels, 3.0 * voxels);
    const double e = trial % 4 == 0 ? bench.uniform(1, 64) : bench.real(0.01, 2.0 * voxels);
    const int region = static_cast<int>(bench.uniform(0, 9));
    const double depth = e * std::ldexp(1.0, region + 1);
    const double offset = trial % 3 == 0 ? 0.0 : bench.real(0, 0.5);
    const int first_ray = static_cast<int>(bench.uniform(-3 * voxels, voxels));
    const int rays = static_cast<int>(bench.uniform(1, 4 * voxels));
    const int slices = static_cast<int>(bench.uniform(1, std::min(voxels, 600)));
    const int direction = trial % 2 == 0 ? -1 : 1;
    const int first_slice = direction < 0 ? slices - 1 : 0;
    const double from_eye = offset + first_ray - eye;
    auto fixed = [&](double x) { return std::llround(std::ldexp(x, f.position_frac_bits)); };
    AxisRegisters regs;
    regs.first_position = fixed(eye + from_eye * (first_slice + e) / depth);
    regs.first_spacing = fixed((first_slice + e) / depth);
    regs.position_step = fixed(direction * from_eye / depth);
    regs.spacing_step = fixed(direction / depth);
    regs.rays = rays;
    regs.voxels = voxels;

    hls::stream<AxisPosition> out("positions");
    ray_stepper(regs.first_position, regs.first_spacing, regs.position_step, regs.spacing_step,
                regs.rays, regs.voxels, slices, out);
    for (int n = 0; n < slices; ++n) {
      const double z = first_slice + direction * n;
      for (int k = 0; k < rays; ++k) {
        const AxisPosition got = out.read();
        const __int128 closed =
            static_cast<__int128>(regs.first_position) +
            static_cast<__int128>(n) * regs.position_step +
            static_cast<__int128>(k) *
                (regs.first_spacing + static_cast<__int128>(n) * regs.spacing_step);
        const int shift = f.position_frac_bits - f.weight_bits;
        const __int128 weighted = (closed + (static_cast<__int128>(1) << (shift - 1))) >> shift;
        const __int128 last = static_cast<__int128>(voxels - 1) << f.weight_bits;
        const bool inside = weighted >= 0 && weighted <= last;
        const bool equal =
            got.in_volume == inside && (!inside || static_cast<__int128>(got.weighted) == weighted);
        bench.check(equal, "trial " + std::to_string(trial) + " slice " + std::to_string(n) +
                               " ray " + std::to_string(k) + ": got " +
                               std::to_string(got.weighted) + " expected " +
                               std::to_string(static_cast<long long>(weighted)));
        if (inside) {
          const double exact = eye + (offset + first_ray + k - eye) * (z + e) / depth;
          const double stepped = std::ldexp(static_cast<double>(closed), -f.position_frac_bits);
          worst_drift = std::max(worst_drift, std::fabs(stepped - exact));
        }
      }
    }
  }
  const double half_weight = std::ldexp(0.5, -f.weight_bits);
  std::printf(
      "ray_stepper: worst drift %.3g voxel against exact positions (bound %.3g: half a "
      "weight step)\n",
      worst_drift, half_weight);
  bench.check(worst_drift < half_weight, "drift bound");
  return bench.finish();
}
