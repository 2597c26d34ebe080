// The merge unit RTL (or its Yosys netlist) against the golden hw::bartlett_merge: random
// source and destination windows and shifts (edges, rays outside the source, windows apart),
// then the region boundaries of real plans (the checker phantom's paper view and a close view
// of a 32^3 Colin27 crop, several regions each) over random rays, under random TVALID/TREADY
// stalls on both streams and ap_ctrl_hs per boundary.
#include <filesystem>

#include "axis_bench.h"
#include "hls/resampler/resampler.h"
#include "host/registers.h"
#include "reference/frame.h"
#include MODEL_HEADER

namespace {

using namespace erp;

struct Boundary {
  hw::WindowAxis sx, sy, dx, dy;
  int shift_x = 0, shift_y = 0;
};

// One merge: start, stream the source, compare every merged ray. False on a broken handshake.
bool run_merge(rtl::Harness<MODEL>& h, std::mt19937_64& rng, const char* name, const Boundary& b,
               const std::vector<hw::Rgba16>& src) {
  const hw::Formats& f = hw::kDefaultFormats;
  std::vector<hw::Rgba16> want(static_cast<std::size_t>(b.dx.count) * b.dy.count);
  hw::bartlett_merge(src.data(), b.sx, b.sy, b.shift_x, b.shift_y, want.data(), b.dx, b.dy, f);
  std::uniform_real_distribution<double> coin(0, 1);
  MODEL& m = *h.model;
  rtl::BenchResult& r = h.result;
  rtl::SimulationTimer timer(r);
  m.src_x_first = b.sx.first, m.src_x_count = b.sx.count;
  m.src_y_first = b.sy.first, m.src_y_count = b.sy.count;
  m.dst_x_first = b.dx.first, m.dst_x_count = b.dx.count;
  m.dst_y_first = b.dy.first, m.dst_y_count = b.dy.count;
  m.shift_x = b.shift_x, m.shift_y = b.shift_y;
  m.ap_start = 1;
  h.tick();
  m.ap_start = 0;
  const double p_valid = 0.3 + 0.7 * coin(rng), p_ready = 0.3 + 0.7 * coin(rng);
  std::size_t sent = 0, received = 0;
  bool done = false;
  const long long limit = r.cycles + 60ll * (src.size() + 9 * want.size()) + 200;
  while (!done && r.cycles < limit) {
    const bool offer = sent < src.size() && coin(rng) < p_valid;
    m.source_TVALID = offer;
    if (offer) rtl::write_port(m.source_TDATA, rtl::pack_rgba(src[sent], f.accum_bits));
    m.merged_TREADY = coin(rng) < p_ready;
    m.eval();
    if (offer && m.source_TREADY) ++sent;
    if (m.merged_TVALID && m.merged_TREADY) {
      ++r.beats;
      const hw::Rgba16 got = rtl::unpack_rgba(rtl::read_port(m.merged_TDATA, 2), f.accum_bits);
      const bool same = received < want.size() && got.r == want[received].r &&
                        got.g == want[received].g && got.b == want[received].b &&
                        got.a == want[received].a;
      if (!same) {
        if (r.mismatches == 0) {
          std::printf("%s: first mismatch at merged ray %zu of %zu: got a %u expected %u\n", name,
                      received, want.size(), got.a, received < want.size() ? want[received].a : 0u);
        }
        ++r.mismatches;
      }
      ++received;
    }
    if (m.ap_done) done = true;
    h.tick();
  }
  if (!done || received != want.size() || sent != src.size()) {
    std::printf("%s: a merge ended after %zu of %zu rays, %zu of %zu source rays read (done %d)\n",
                name, received, want.size(), sent, src.size(), done);
    std::printf("%s: source x %d+%d y %d+%d, destination x %d+%d y %d+%d, shift %d,%d\n", name,
                b.sx.first, b.sx.count, b.sy.first, b.sy.count, b.dx.first, b.dx.count, b.dy.first,
                b.dy.count, b.shift_x, b.shift_y);
    r.mismatches += static_cast<long long>(want.size() - std::min(received, want.size())) + 1;
    return false;
  }
  return true;
}

std::vector<hw::Rgba16> random_rays(std::mt19937_64& rng, std::size_t n, int bits) {
  const std::uint32_t max = (1u << bits) - 1;
  std::vector<hw::Rgba16> rays(n);
  for (hw::Rgba16& ray : rays) {
    const int kind = static_cast<int>(rng() % 3);
    auto v = [&] {
      return kind == 0 ? 0u : (kind == 1 ? max : static_cast<std::uint32_t>(rng() % (max + 1)));
    };
    ray = {v(), v(), v(), v()};
  }
  return rays;
}

// Every boundary between regions of a real view's plan, back to front.
std::vector<Boundary> plan_boundaries(const SceneRequest& request) {
  const Scene scene = load_scene(request);
  ThreadPool pool(1);
  const RenderOptions options;
  const FrameSetup setup = prepare_frame(scene, options, pool);
  const hw::FrameRegisters regs =
      host::make_registers(setup.plan, setup.camera, options, hw::kDefaultFormats);
  std::vector<Boundary> out;
  for (std::size_t i = regs.regions.size() - 1; i >= 1; --i) {
    const auto &back = regs.regions[i], &front = regs.regions[i - 1];
    out.push_back({back.x, back.y, front.x, front.y, back.shift_x, back.shift_y});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const int F = hw::kDefaultFormats.accum_bits;
  std::mt19937_64 rng(options.seed);
  rtl::Harness<MODEL> h(options);
  h.model->ap_start = 0;
  h.model->source_TVALID = 0;
  h.model->merged_TREADY = 0;
  h.reset();
  int merges = 0;
  auto axis = [&] {
    return hw::WindowAxis{static_cast<int>(rng() % 81) - 40, 1 + static_cast<int>(rng() % 40)};
  };
  for (int trial = 0; trial < 150; ++trial) {
    const Boundary b{axis(),
                     axis(),
                     axis(),
                     axis(),
                     static_cast<int>(rng() % 61) - 30,
                     static_cast<int>(rng() % 61) - 30};
    if (!run_merge(h, rng, name, b, random_rays(rng, std::size_t(b.sx.count) * b.sy.count, F))) {
      return rtl::verdict(name, h.result);
    }
    ++merges;
  }
  SceneRequest checker;
  checker.phantom = "checker:32";
  std::vector<std::pair<std::string, SceneRequest>> views{{"checker:32 paper view", checker}};
  const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  if (std::filesystem::exists(ch2)) {
    SceneRequest mri;
    mri.volume_path = ch2;
    mri.crop = std::array<int, 6>{74, 92, 74, 32, 32, 32};
    mri.eye = Vec3{15.5, 15.5, -10};
    views.push_back({"Colin27 crop, close", mri});
  } else {
    std::printf("%s: FAIL: %s missing (install mricron-data)\n", name, ch2.c_str());
    ++h.result.mismatches;
  }
  for (const auto& [what, request] : views) {
    const auto boundaries = plan_boundaries(request);
    for (const Boundary& b : boundaries) {
      if (!run_merge(h, rng, name, b, random_rays(rng, std::size_t(b.sx.count) * b.sy.count, F))) {
        return rtl::verdict(name, h.result);
      }
      ++merges;
    }
    std::printf("%s: %s: %zu region boundaries\n", name, what.c_str(), boundaries.size());
  }
  std::printf("%s: %d merges\n", name, merges);
  return rtl::verdict(name, h.result);
}
