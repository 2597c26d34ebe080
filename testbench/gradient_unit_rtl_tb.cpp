// The gradient unit RTL (or its Yosys netlist) against hw::central_differences: random
// neighbourhoods with every border combination, then every voxel of two real volumes (the
// checker phantom at 32^3 and a 32^3 crop of Colin27), their neighbourhoods gathered from the
// volume and their gradients those of the golden hw::gradient_rows, under random stalls.
#include <filesystem>

#include "axis_bench.h"
#include "bench_scenes.h"
#include "hls/golden/golden.h"
#include "host/registers.h"
#include "reference/scene.h"
#include MODEL_HEADER

namespace {

struct Ports {
  static auto& in_data(MODEL& m) { return m.neighbours_TDATA; }
  static auto& in_valid(MODEL& m) { return m.neighbours_TVALID; }
  static auto& in_ready(MODEL& m) { return m.neighbours_TREADY; }
  static auto& out_data(MODEL& m) { return m.gradients_TDATA; }
  static auto& out_valid(MODEL& m) { return m.gradients_TVALID; }
  static auto& out_ready(MODEL& m) { return m.gradients_TREADY; }
};

// Every voxel's neighbourhood, the neighbour past a border being the voxel itself, and its
// gradient as the golden slice pass computes it.
void volume_beats(const erp::hw::VoxelMemory& v, std::vector<erp::rtl::Words>& in,
                  std::vector<erp::rtl::Words>& out, int voxel_bits) {
  using namespace erp;
  const int n[3] = {v.dims[0], v.dims[1], v.dims[2]};
  hw::SliceWork work;
  const std::size_t plane = static_cast<std::size_t>(n[0]) * n[1];
  work.gx.resize(plane), work.gy.resize(plane), work.gz.resize(plane);
  auto at = [&](int x, int y, int z) {
    return v.words[(static_cast<std::size_t>(z) * n[1] + y) * n[0] + x];
  };
  for (int z = 0; z < n[2]; ++z) {
    hw::gradient_rows(v, z, 0, n[1], work);
    for (int y = 0; y < n[1]; ++y) {
      for (int x = 0; x < n[0]; ++x) {
        const int p[3] = {x, y, z};
        hw::GradientNeighbours g;
        for (int a = 0; a < 3; ++a) {
          int lo[3] = {x, y, z}, hi[3] = {x, y, z};
          lo[a] = p[a] > 0 ? p[a] - 1 : p[a];
          hi[a] = p[a] < n[a] - 1 ? p[a] + 1 : p[a];
          g.before[a] = at(lo[0], lo[1], lo[2]);
          g.after[a] = at(hi[0], hi[1], hi[2]);
          g.border[a] = p[a] == 0 || p[a] == n[a] - 1;
        }
        const std::size_t i = static_cast<std::size_t>(y) * n[0] + x;
        in.push_back(rtl::pack_gradient_neighbours(g, voxel_bits));
        out.push_back(rtl::pack_voxel_gradient({{work.gx[i], work.gy[i], work.gz[i]}}));
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace erp;
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  const int V = f.voxel_bits, max = (1 << V) - 1;
  std::mt19937_64 rng(options.seed);
  std::vector<rtl::Words> inputs, expected;
  for (int i = 0; i < 100000; ++i) {
    hw::GradientNeighbours g;
    const int kind = static_cast<int>(rng() % 3);
    for (int a = 0; a < 3; ++a) {
      auto value = [&] {
        return static_cast<std::uint16_t>(kind == 0   ? 0
                                          : kind == 1 ? (rng() & 1) * max
                                                      : rng() % (max + 1));
      };
      g.before[a] = value(), g.after[a] = value();
      g.border[a] = (i >> a) & 1;
    }
    inputs.push_back(rtl::pack_gradient_neighbours(g, V));
    expected.push_back(rtl::pack_voxel_gradient(hw::central_differences(g)));
  }
  auto r = rtl::run_stream<MODEL, Ports>(name, inputs, expected, 3, options);

  std::vector<std::pair<std::string, SceneRequest>> volumes;
  SceneRequest checker;
  checker.phantom = "checker:32";
  volumes.push_back({"checker:32", checker});
  if (const auto mri = rtl::colin27_crop(name)) {
    volumes.push_back({"Colin27 crop 32^3", *mri});
  } else {
    ++r.mismatches;
  }
  for (const auto& [what, request] : volumes) {
    const Scene scene = load_scene(request);
    const hw::VoxelMemory memory = host::quantise_index_volume(scene.volume, scene.window, f);
    std::vector<rtl::Words> in, out;
    volume_beats(memory, in, out, V);
    const auto replay = rtl::run_stream<MODEL, Ports>(name, in, out, 3, options);
    std::printf("%s: every voxel of %s: %lld beats, %lld mismatches\n", name, what.c_str(),
                replay.beats, replay.mismatches);
    r.beats += replay.beats, r.cycles += replay.cycles, r.mismatches += replay.mismatches;
    r.seconds += replay.seconds;
  }
  return rtl::verdict(name, r);
}
