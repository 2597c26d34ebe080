// The combine unit RTL (or its Yosys netlist) against FrameEngine::finish's step: the golden
// bartlett_merge of the back part with the front part composited over it. Random boundaries,
// then those of real plans (boundary_bench.h), random parts, random TVALID/TREADY stalls on
// all three streams, ap_ctrl_hs per boundary.
#include "boundary_bench.h"
#include MODEL_HEADER

namespace {

using namespace erp;

bool run_combine(rtl::Harness<MODEL>& h, std::mt19937_64& rng, const char* name,
                 const rtl::Boundary& b) {
  const hw::Formats& f = hw::kDefaultFormats;
  const int bits = f.accum_bits;
  const auto behind = rtl::random_rays(rng, std::size_t(b.sx.count) * b.sy.count, bits);
  const auto front = rtl::random_rays(rng, std::size_t(b.dx.count) * b.dy.count, bits);
  std::vector<hw::Rgba16> want(front.size());
  hw::bartlett_merge(behind.data(), b.sx, b.sy, b.shift_x, b.shift_y, want.data(), b.dx, b.dy, f);
  for (std::size_t k = 0; k < want.size(); ++k) want[k] = hw::composite_b2f(want[k], front[k], f);
  std::uniform_real_distribution<double> coin(0, 1);
  MODEL& m = *h.model;
  rtl::BenchResult& r = h.result;
  rtl::SimulationTimer timer(r);
  rtl::start_boundary(h, b);
  const double p_valid = 0.3 + 0.7 * coin(rng), p_ready = 0.3 + 0.7 * coin(rng);
  std::size_t sent_behind = 0, sent_front = 0, received = 0;
  bool done = false;
  const long long limit =
      r.cycles + 60ll * (behind.size() + 9 * want.size()) + 4 * rtl::walk_area(b) + 200;
  while (!done && r.cycles < limit) {
    const bool offer_behind = sent_behind < behind.size() && coin(rng) < p_valid;
    const bool offer_front = sent_front < front.size() && coin(rng) < p_valid;
    m.behind_TVALID = offer_behind;
    if (offer_behind) rtl::write_port(m.behind_TDATA, rtl::pack_rgba(behind[sent_behind], bits));
    m.front_TVALID = offer_front;
    if (offer_front) rtl::write_port(m.front_TDATA, rtl::pack_rgba(front[sent_front], bits));
    m.combined_TREADY = coin(rng) < p_ready;
    m.eval();
    if (offer_behind && m.behind_TREADY) ++sent_behind;
    if (offer_front && m.front_TREADY) ++sent_front;
    if (m.combined_TVALID && m.combined_TREADY) {
      ++r.beats;
      const hw::Rgba16 got = rtl::unpack_rgba(rtl::read_port(m.combined_TDATA, 2), bits);
      const bool same = received < want.size() && got.r == want[received].r &&
                        got.g == want[received].g && got.b == want[received].b &&
                        got.a == want[received].a;
      if (!same) {
        if (r.mismatches == 0) {
          std::printf("%s: first mismatch at ray %zu of %zu: got a %u expected %u\n", name,
                      received, want.size(), got.a, received < want.size() ? want[received].a : 0u);
        }
        ++r.mismatches;
      }
      ++received;
    }
    if (m.ap_done) done = true;
    h.tick();
  }
  if (!done || received != want.size() || sent_behind != behind.size() ||
      sent_front != front.size()) {
    std::printf("%s: a boundary ended after %zu of %zu rays (done %d)\n", name, received,
                want.size(), done);
    r.mismatches += static_cast<long long>(want.size() - std::min(received, want.size())) + 1;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  std::mt19937_64 rng(options.seed);
  rtl::Harness<MODEL> h(options);
  h.model->ap_start = 0;
  h.model->behind_TVALID = 0;
  h.model->front_TVALID = 0;
  h.model->combined_TREADY = 0;
  h.reset();
  auto axis = [&] {
    return hw::WindowAxis{static_cast<int>(rng() % 81) - 40, 1 + static_cast<int>(rng() % 40)};
  };
  std::vector<rtl::Boundary> boundaries;
  for (int trial = 0; trial < 100; ++trial) {
    boundaries.push_back({axis(), axis(), axis(), axis(), static_cast<int>(rng() % 61) - 30,
                          static_cast<int>(rng() % 61) - 30});
  }
  SceneRequest checker;
  checker.phantom = "checker:32";
  // The frame's end runs back to front over the front-to-back parts.
  for (const auto& b : rtl::plan_boundaries(checker, false)) boundaries.push_back(b);
  for (const rtl::Boundary& b : boundaries) {
    if (!run_combine(h, rng, name, b)) break;
  }
  std::printf("%s: %zu boundaries\n", name, boundaries.size());
  return rtl::verdict(name, h.result);
}
