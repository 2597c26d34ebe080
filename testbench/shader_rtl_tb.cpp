// The shader RTL against the golden shader kernel: random tables loaded through the table
// port, random lights, anisotropy and fade lengths, Phong on and off, samples and gradients
// from zero and tiny to full scale and axis-aligned, under random TVALID/TREADY stalls.
#include <cmath>
#include <memory>

#include "axis_bench.h"
#include "hls/shader/shader.h"
#include "recorded_frames.h"
#include MODEL_HEADER

namespace {

struct Ports {
  static auto& in_data(MODEL& m) { return m.requests_TDATA; }
  static auto& in_valid(MODEL& m) { return m.requests_TVALID; }
  static auto& in_ready(MODEL& m) { return m.requests_TREADY; }
  static auto& out_data(MODEL& m) { return m.colours_TDATA; }
  static auto& out_valid(MODEL& m) { return m.colours_TVALID; }
  static auto& out_ready(MODEL& m) { return m.colours_TREADY; }
};

}  // namespace

// Loads the tables and registers through the kernel's ports, then streams the requests.
erp::rtl::BenchResult run_shader(const char* name, const erp::hw::ShaderTables& tables,
                                 const erp::hw::ShaderRegisters& regs,
                                 const std::vector<erp::hw::ShaderRequest>& requests,
                                 const std::vector<erp::hw::Rgba16>& colours,
                                 const erp::rtl::BenchOptions& options);

int main(int argc, char** argv) {
  using namespace erp;
  const char* name = BENCH_NAME;
  rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> coin(0, 1);
  auto uniform = [&](std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
  };
  auto tables = std::make_unique<hw::ShaderTables>();
  for (int i = 0; i < (1 << f.voxel_bits); ++i) {
    for (int c = 0; c < 3; ++c)
      tables->rgba[i][c] = static_cast<std::uint16_t>(uniform(0, (1 << f.colour_bits) - 1));
    const int kind = static_cast<int>(rng() % 3);
    tables->rgba[i][3] = static_cast<std::uint16_t>(
        kind == 0 ? 0
                  : (kind == 1 ? (1 << f.alpha_bits) - 1 : uniform(0, (1 << f.alpha_bits) - 1)));
  }
  for (int i = 0; i < (1 << f.normal_bits); ++i) {
    tables->reflectance[i][0] =
        static_cast<std::uint16_t>(uniform(0, (1 << f.reflectance_bits) - 1));
    tables->reflectance[i][1] =
        static_cast<std::uint16_t>(uniform(0, (1 << f.reflectance_bits) - 1));
  }
  rtl::BenchResult total;
  for (int trial = 0; trial < 8; ++trial) {
    hw::ShaderRegisters regs;
    const double theta = coin(rng) * M_PI, phi = coin(rng) * 2 * M_PI;
    const double l[3] = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta)};
    for (int i = 0; i < 3; ++i) {
      regs.light[i] = static_cast<std::int32_t>(std::lround(l[i] * (1 << hw::kLightFracBits)));
      regs.anisotropy[i] = static_cast<std::int32_t>(
          trial % 3 == 0 ? (1 << hw::kAnisotropyFracBits)
                         : uniform(1 << 12, 1 << hw::kAnisotropyFracBits));
    }
    // Fade lengths up to 2^33: their reciprocals' shifts reach 57, past the strength's width.
    regs.fade_reciprocal =
        hw::fade_reciprocal_of(trial % 4 == 0   ? 1
                               : trial % 4 == 2 ? uniform(1 << 16, std::int64_t{1} << 33)
                                                : uniform(1, 1 << 16));
    regs.phong = trial % 4 != 3;
    std::vector<hw::ShaderRequest> requests;
    const int count = 15000;
    const int gmax = (2 << f.voxel_bits) << f.gradient_frac_bits;
    for (int i = 0; i < count; ++i) {
      hw::ShaderRequest q;
      q.sample = static_cast<std::uint16_t>(uniform(0, (1 << f.voxel_bits) - 1));
      const int kind = static_cast<int>(rng() % 5);
      for (int c = 0; c < 3; ++c) {
        q.gradient[c] =
            static_cast<std::int32_t>(kind == 0   ? 0
                                      : kind == 1 ? uniform(-2, 2)
                                      : kind == 2 ? (c == i % 3 ? uniform(-gmax, gmax) : 0)
                                                  : uniform(-gmax, gmax));
      }
      requests.push_back(q);
    }
    hls::stream<hw::ShaderRequest> in("requests");
    hls::stream<hw::Rgba16> out("colours");
    for (const auto& q : requests) in.write(q);
    hw::load_shader_tables(*tables);
    hw::shade_through_top(regs, in, out, count);
    std::vector<hw::Rgba16> expected;
    for (int i = 0; i < count; ++i) expected.push_back(out.read());
    options.seed = rng();
    const auto r = run_shader(name, *tables, regs, requests, expected, options);
    total.beats += r.beats, total.cycles += r.cycles, total.mismatches += r.mismatches;
    total.seconds += r.seconds;
    if (r.mismatches) break;
  }
  // Then the shaded samples of real frames, with their tables and registers.
  for (const auto& frame : rtl::recorded_frames()) {
    const auto r = run_shader(name, *frame.frame.tables, frame.frame.registers->shader,
                              frame.record.shader_in, frame.record.shader_out, options);
    std::printf("%s: replay of %s: %lld beats, %lld mismatches\n", name, frame.name.c_str(),
                r.beats, r.mismatches);
    total.beats += r.beats, total.cycles += r.cycles, total.mismatches += r.mismatches;
    total.seconds += r.seconds;
  }
  return rtl::verdict(name, total);
}

erp::rtl::BenchResult run_shader(const char* name, const erp::hw::ShaderTables& tables,
                                 const erp::hw::ShaderRegisters& regs,
                                 const std::vector<erp::hw::ShaderRequest>& requests,
                                 const std::vector<erp::hw::Rgba16>& colours,
                                 const erp::rtl::BenchOptions& options) {
  using namespace erp;
  const hw::Formats& f = hw::kDefaultFormats;
  std::vector<rtl::Words> inputs, expected;
  for (const auto& q : requests) inputs.push_back(rtl::pack_shader_request(q));
  for (const auto& c : colours) expected.push_back(rtl::pack_rgba(c, f.accum_bits));
  const auto setup = [&](MODEL& m, const std::function<void()>& tick) {
    m.light_x = regs.light[0], m.light_y = regs.light[1], m.light_z = regs.light[2];
    m.anisotropy_x = regs.anisotropy[0], m.anisotropy_y = regs.anisotropy[1];
    m.anisotropy_z = regs.anisotropy[2];
    m.fade_reciprocal = regs.fade_reciprocal;
    m.phong = regs.phong;
    m.table_we = 1;
    for (const rtl::TableWrite& w : rtl::shader_table_writes(tables)) {
      m.table_select = w.reflectance;
      m.table_address = static_cast<std::uint16_t>(w.address);
      m.table_data = w.data;
      tick();
    }
    m.table_we = 0;
  };
  return rtl::run_stream<MODEL, Ports>(name, inputs, expected, (4 * f.accum_bits + 31) / 32,
                                       options, setup);
}
