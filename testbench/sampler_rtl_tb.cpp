// The sampler RTL against the golden sampler kernel: random slices (edges, full scale, zero)
// loaded through the voxel stream, then random positions (voxel centres, the last voxel,
// anywhere) under random TVALID/TREADY stalls on all three streams.
#include <memory>

#include "axis_bench.h"
#include "hls/sampler/sampler.h"
#include MODEL_HEADER

int main(int argc, char** argv) {
  using namespace erp;
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  const int one = 1 << f.weight_bits;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> coin(0, 1);
  auto context = std::make_unique<VerilatedContext>();
  if (options.trace) context->traceEverOn(true);
  auto m = std::make_unique<MODEL>(context.get());
  std::unique_ptr<VerilatedVcdC> waves;
  if (options.trace) {
    waves = std::make_unique<VerilatedVcdC>();
    m->trace(waves.get(), 99);
    waves->open(options.trace_path.c_str());
  }
  rtl::BenchResult r;
  auto tick = [&] {
    m->ap_clk = 1;
    m->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    m->ap_clk = 0;
    m->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    ++r.cycles;
  };
  m->ap_rst_n = 0;
  m->ap_start = 0;
  m->voxels_TVALID = m->requests_TVALID = m->samples_TREADY = 0;
  for (int i = 0; i < 4; ++i) tick();
  m->ap_rst_n = 1;

  const int max_value = (1 << f.voxel_bits) - 1;
  while (r.beats < 110000) {
    const int nx = 2 + static_cast<int>(rng() % (hw::kMaxSliceSide - 1));
    const int ny = 2 + static_cast<int>(rng() % (hw::kMaxSliceSide - 1));
    const int count = 1000 + static_cast<int>(rng() % 4000);
    std::vector<std::uint16_t> slice(static_cast<std::size_t>(nx) * ny);
    for (auto& v : slice) {
      const int kind = static_cast<int>(rng() % 8);
      v = static_cast<std::uint16_t>(kind == 0 ? 0
                                               : (kind == 1 ? max_value : rng() % (max_value + 1)));
    }
    std::vector<hw::SamplerRequest> requests(count);
    for (auto& q : requests) {
      auto coordinate = [&](int n) {
        switch (rng() % 5) {
          case 0:
            return 0;
          case 1:
            return (n - 1) * one;
          case 2:
            return static_cast<int>(rng() % n) * one;
          default:
            return static_cast<int>(rng() % ((n - 1) * one + 1));
        }
      };
      q.x_weighted = coordinate(nx);
      q.y_weighted = coordinate(ny);
    }
    // The golden kernel on the same streams.
    hls::stream<std::uint16_t> voxels("voxels"), samples("samples");
    hls::stream<hw::SamplerRequest> reqs("requests");
    for (auto v : slice) voxels.write(v);
    for (auto& q : requests) reqs.write(q);
    hw::sampler(voxels, nx, ny, reqs, samples, count);

    rtl::SimulationTimer timer(r);
    m->nx = nx;
    m->ny = ny;
    m->count = count;
    m->ap_start = 1;
    tick();
    m->ap_start = 0;
    std::size_t loaded = 0, sent = 0, received = 0;
    const double p_valid = 0.3 + 0.7 * coin(rng), p_ready = 0.3 + 0.7 * coin(rng);
    bool done = false;
    const long long limit = r.cycles + 40ll * (slice.size() + requests.size()) + 100;
    while (!done && r.cycles < limit) {
      const bool offer_voxel = loaded < slice.size() && coin(rng) < p_valid;
      m->voxels_TVALID = offer_voxel;
      if (offer_voxel) m->voxels_TDATA = slice[loaded];
      const bool offer_request = sent < requests.size() && coin(rng) < p_valid;
      m->requests_TVALID = offer_request;
      if (offer_request) {
        m->requests_TDATA =
            static_cast<std::uint64_t>(static_cast<std::uint32_t>(requests[sent].x_weighted)) |
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(requests[sent].y_weighted))
             << 32);
      }
      m->samples_TREADY = coin(rng) < p_ready;
      m->eval();
      if (offer_voxel && m->voxels_TREADY) ++loaded;
      if (offer_request && m->requests_TREADY) ++sent;
      if (m->samples_TVALID && m->samples_TREADY) {
        const std::uint16_t want = samples.read();
        ++r.beats;
        if (m->samples_TDATA != want) {
          if (r.mismatches == 0) {
            std::printf(
                "%s: first mismatch at sample %zu of a %dx%d slice: got %u expected %u (x %d, y "
                "%d)\n",
                name, received, nx, ny, unsigned(m->samples_TDATA), unsigned(want),
                requests[received].x_weighted, requests[received].y_weighted);
          }
          ++r.mismatches;
        }
        ++received;
      }
      if (m->ap_done) done = true;
      tick();
    }
    if (!done || received != requests.size()) {
      std::printf("%s: frame of %d requests ended after %zu samples (done %d)\n", name, count,
                  received, done);
      r.mismatches += static_cast<long long>(requests.size() - received) + 1;
      break;
    }
  }
  if (waves) waves->close();
  m->final();
  return rtl::verdict(name, r);
}
