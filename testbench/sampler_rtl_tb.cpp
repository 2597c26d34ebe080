// The sampler RTL against the golden sampler kernel: random slices (edges, full scale, zero)
// loaded through the voxel stream, then random positions (voxel centres, the last voxel,
// anywhere) under random TVALID/TREADY stalls on all three streams; then every slice of real
// frames.
#include "axis_bench.h"
#include "hls/sampler/sampler.h"
#include "recorded_frames.h"
#include MODEL_HEADER

namespace {

using namespace erp;

// One slice: load it, stream the requests, compare every sample. False on a broken handshake.
bool run_slice(rtl::Harness<MODEL>& h, std::mt19937_64& rng, const char* name, int nx, int ny,
               const std::vector<std::uint16_t>& slice,
               const std::vector<hw::SamplerRequest>& requests,
               const std::vector<std::uint16_t>& expected) {
  std::uniform_real_distribution<double> coin(0, 1);
  MODEL& m = *h.model;
  rtl::BenchResult& r = h.result;
  rtl::SimulationTimer timer(r);
  m.nx = nx;
  m.ny = ny;
  m.count = static_cast<std::uint32_t>(requests.size());
  m.ap_start = 1;
  h.tick();
  m.ap_start = 0;
  std::size_t loaded = 0, sent = 0, received = 0;
  const double p_valid = 0.3 + 0.7 * coin(rng), p_ready = 0.3 + 0.7 * coin(rng);
  bool done = false;
  const long long limit = r.cycles + 40ll * (slice.size() + requests.size()) + 100;
  while (!done && r.cycles < limit) {
    const bool offer_voxel = loaded < slice.size() && coin(rng) < p_valid;
    m.voxels_TVALID = offer_voxel;
    if (offer_voxel) m.voxels_TDATA = slice[loaded];
    const bool offer_request = sent < requests.size() && coin(rng) < p_valid;
    m.requests_TVALID = offer_request;
    if (offer_request) {
      rtl::write_port(m.requests_TDATA, rtl::pack_sampler_request(requests[sent]));
    }
    m.samples_TREADY = coin(rng) < p_ready;
    m.eval();
    if (offer_voxel && m.voxels_TREADY) ++loaded;
    if (offer_request && m.requests_TREADY) ++sent;
    if (m.samples_TVALID && m.samples_TREADY) {
      ++r.beats;
      if (received >= expected.size() || m.samples_TDATA != expected[received]) {
        if (r.mismatches == 0) {
          std::printf("%s: first mismatch at sample %zu of a %dx%d slice: got %u expected %u\n",
                      name, received, nx, ny, unsigned(m.samples_TDATA),
                      received < expected.size() ? unsigned(expected[received]) : 0u);
        }
        ++r.mismatches;
      }
      ++received;
    }
    if (m.ap_done) done = true;
    h.tick();
  }
  if (!done || received != requests.size()) {
    std::printf("%s: a slice of %zu requests ended after %zu samples (done %d)\n", name,
                requests.size(), received, done);
    r.mismatches += static_cast<long long>(requests.size() - received) + 1;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  const int one = 1 << f.weight_bits;
  std::mt19937_64 rng(options.seed);
  rtl::Harness<MODEL> h(options);
  MODEL& m = *h.model;
  m.ap_start = 0;
  m.voxels_TVALID = m.requests_TVALID = m.samples_TREADY = 0;
  h.reset();
  const int max_value = (1 << f.voxel_bits) - 1;
  bool ok = true;
  while (ok && h.result.beats < 110000) {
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
    hls::stream<std::uint16_t> voxels("voxels"), samples("samples");
    hls::stream<hw::SamplerRequest> reqs("requests");
    for (auto v : slice) voxels.write(v);
    for (auto& q : requests) reqs.write(q);
    hw::sampler(voxels, nx, ny, reqs, samples, count);
    std::vector<std::uint16_t> expected;
    for (int i = 0; i < count; ++i) expected.push_back(samples.read());
    ok = run_slice(h, rng, name, nx, ny, slice, requests, expected);
  }
  for (const auto& frame : rtl::recorded_frames()) {
    const long long before = h.result.beats, wrong = h.result.mismatches;
    for (const auto& s : frame.record.slices) {
      if (ok && !s.requests.empty()) {
        ok = run_slice(h, rng, name, s.nx, s.ny, s.voxels, s.requests, s.samples);
      }
    }
    std::printf("%s: replay of %s: %lld beats, %lld mismatches\n", name, frame.name.c_str(),
                h.result.beats - before, h.result.mismatches - wrong);
  }
  return rtl::verdict(name, h.result);
}
