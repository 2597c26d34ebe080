#pragma once
// The bench shared by the resampler's two streaming units (merge_unit, split_unit): random
// source and destination windows and shifts (edges, rays outside the source, windows apart),
// then every region boundary of real plans (the checker phantom's paper view and a close view
// of a 32^3 Colin27 crop) over random rays, each through ap_ctrl_hs with random TVALID/TREADY
// stalls on both streams, every output ray against the golden filter of the whole window.

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "axis_bench.h"
#include "bench_scenes.h"
#include "hls/resampler/resampler.h"
#include "host/registers.h"
#include "reference/frame.h"

namespace erp::rtl {

struct Boundary {
  hw::WindowAxis sx, sy, dx, dy;
  int shift_x = 0, shift_y = 0;
};

// The golden resampling of a whole window: bartlett_merge or bilinear_split.
using BoundaryFilter = void (*)(const hw::Rgba16*, hw::WindowAxis, hw::WindowAxis, int, int,
                                hw::Rgba16*, hw::WindowAxis, hw::WindowAxis, const hw::Formats&);

// Every region boundary of a real view's plan in processing order: back to front (the back
// region is the source) or front to back (the front region is).
inline std::vector<Boundary> plan_boundaries(const SceneRequest& request, bool front_to_back) {
  const Scene scene = load_scene(request);
  ThreadPool pool(1);
  const RenderOptions options;
  const FrameSetup setup = prepare_frame(scene, options, pool);
  const hw::FrameRegisters regs =
      host::make_registers(setup.plan, setup.camera, options, hw::kDefaultFormats);
  std::vector<Boundary> out;
  for (std::size_t i = 1; i < regs.regions.size(); ++i) {
    const auto &front = regs.regions[i - 1], &back = regs.regions[i];
    if (front_to_back) {
      out.push_back({front.x, front.y, back.x, back.y, back.shift_x, back.shift_y});
    } else {
      out.insert(out.begin(), {back.x, back.y, front.x, front.y, back.shift_x, back.shift_y});
    }
  }
  return out;
}

inline std::vector<hw::Rgba16> random_rays(std::mt19937_64& rng, std::size_t n, int bits) {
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

// The grid positions a unit may walk for a boundary: the box holding the source window, the
// destination window and the destination's gathering grid (2 * (first + j) - shift, one ray
// either side). Windows far apart leave a wide empty gap to walk, a step a clock.
inline long long walk_area(const Boundary& b) {
  auto span = [](hw::WindowAxis s, hw::WindowAxis d, int shift) {
    const int lo = std::min({s.first, d.first, 2 * d.first - shift - 1});
    const int hi =
        std::max({s.first + s.count, d.first + d.count, 2 * (d.first + d.count) - shift + 1});
    return static_cast<long long>(hi - lo + 1);
  };
  return span(b.sx, b.dx, b.shift_x) * span(b.sy, b.dy, b.shift_y);
}

// Sets a unit's boundary registers and pulses ap_start for one clock.
template <typename Model>
void start_boundary(Harness<Model>& h, const Boundary& b) {
  Model& m = *h.model;
  m.src_x_first = b.sx.first, m.src_x_count = b.sx.count;
  m.src_y_first = b.sy.first, m.src_y_count = b.sy.count;
  m.dst_x_first = b.dx.first, m.dst_x_count = b.dx.count;
  m.dst_y_first = b.dy.first, m.dst_y_count = b.dy.count;
  m.shift_x = b.shift_x, m.shift_y = b.shift_y;
  m.ap_start = 1;
  h.tick();
  m.ap_start = 0;
}

// `Out` names the model's output stream: static data(m), valid(m), ready(m).
template <typename Model, typename Out>
class BoundaryBench {
 public:
  BoundaryBench(const char* name, BoundaryFilter golden, const BenchOptions& options)
      : name_(name), golden_(golden), rng_(options.seed), h_(options) {
    h_.model->ap_start = 0;
    h_.model->source_TVALID = 0;
    Out::ready(*h_.model) = 0;
    h_.reset();
  }

  // One boundary: start, stream the source, compare every output ray. False on a broken
  // handshake (the bench then stops).
  bool run(const Boundary& b) {
    const int bits = hw::kDefaultFormats.accum_bits;
    const std::vector<hw::Rgba16> src =
        random_rays(rng_, static_cast<std::size_t>(b.sx.count) * b.sy.count, bits);
    std::vector<hw::Rgba16> want(static_cast<std::size_t>(b.dx.count) * b.dy.count);
    golden_(src.data(), b.sx, b.sy, b.shift_x, b.shift_y, want.data(), b.dx, b.dy,
            hw::kDefaultFormats);
    std::uniform_real_distribution<double> coin(0, 1);
    Model& m = *h_.model;
    BenchResult& r = h_.result;
    SimulationTimer timer(r);
    start_boundary(h_, b);
    const double p_valid = 0.3 + 0.7 * coin(rng_), p_ready = 0.3 + 0.7 * coin(rng_);
    std::size_t sent = 0, received = 0;
    bool done = false;
    const long long limit =
        r.cycles + 60ll * (src.size() + 9 * want.size()) + 4 * walk_area(b) + 200;
    while (!done && r.cycles < limit) {
      const bool offer = sent < src.size() && coin(rng_) < p_valid;
      m.source_TVALID = offer;
      if (offer) write_port(m.source_TDATA, pack_rgba(src[sent], bits));
      Out::ready(m) = coin(rng_) < p_ready;
      m.eval();
      if (offer && m.source_TREADY) ++sent;
      if (Out::valid(m) && Out::ready(m)) {
        ++r.beats;
        const hw::Rgba16 got = unpack_rgba(read_port(Out::data(m), 2), bits);
        const bool same = received < want.size() && got.r == want[received].r &&
                          got.g == want[received].g && got.b == want[received].b &&
                          got.a == want[received].a;
        if (!same) {
          if (r.mismatches == 0) {
            std::printf("%s: first mismatch at ray %zu of %zu: got a %u expected %u\n", name_,
                        received, want.size(), got.a,
                        received < want.size() ? want[received].a : 0u);
          }
          ++r.mismatches;
        }
        ++received;
      }
      if (m.ap_done) done = true;
      h_.tick();
    }
    if (!done || received != want.size() || sent != src.size()) {
      std::printf(
          "%s: a boundary ended after %zu of %zu rays, %zu of %zu source rays read "
          "(done %d)\n",
          name_, received, want.size(), sent, src.size(), done);
      std::printf("%s: source x %d+%d y %d+%d, destination x %d+%d y %d+%d, shift %d,%d\n", name_,
                  b.sx.first, b.sx.count, b.sy.first, b.sy.count, b.dx.first, b.dx.count,
                  b.dy.first, b.dy.count, b.shift_x, b.shift_y);
      r.mismatches += static_cast<long long>(want.size() - std::min(received, want.size())) + 1;
      return false;
    }
    return true;
  }

  // The random boundaries, then those of the real plans; the verdict.
  int run_all(bool front_to_back) {
    int boundaries = 0;
    auto axis = [&] {
      return hw::WindowAxis{static_cast<int>(rng_() % 81) - 40, 1 + static_cast<int>(rng_() % 40)};
    };
    for (int trial = 0; trial < 150; ++trial) {
      const Boundary b{axis(),
                       axis(),
                       axis(),
                       axis(),
                       static_cast<int>(rng_() % 61) - 30,
                       static_cast<int>(rng_() % 61) - 30};
      if (!run(b)) return verdict(name_, h_.result);
      ++boundaries;
    }
    SceneRequest checker;
    checker.phantom = "checker:32";
    std::vector<std::pair<std::string, SceneRequest>> views{{"checker:32 paper view", checker}};
    if (const auto mri = colin27_crop(name_)) {
      views.push_back({"Colin27 crop, close", *mri});
    } else {
      ++h_.result.mismatches;
    }
    for (const auto& [what, request] : views) {
      const auto real = plan_boundaries(request, front_to_back);
      for (const Boundary& b : real) {
        if (!run(b)) return verdict(name_, h_.result);
        ++boundaries;
      }
      std::printf("%s: %s: %zu region boundaries\n", name_, what.c_str(), real.size());
    }
    std::printf("%s: %d boundaries\n", name_, boundaries);
    return verdict(name_, h_.result);
  }

 private:
  const char* name_;
  BoundaryFilter golden_;
  std::mt19937_64 rng_;
  Harness<Model> h_;
};

}  // namespace erp::rtl
