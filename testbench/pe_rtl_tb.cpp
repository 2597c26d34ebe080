// One PE's RTL (column banks and gradient unit -> sampler -> shader -> sample gate ->
// compositor around its buffer bank) against the golden FrameEngine over whole frames, shaded
// and unshaded, back to front and front to back. The bench plays the PE's neighbours: for every
// slice of the frame the distributor's columns, the columns either side and the right
// neighbour's gradient plane stream in (the banks take them as slots free), the rays this PE
// owns stream in slice by slice, and the compositing buffer is loaded through the bank's port
// at each region's start. Every gradient the PE streams to its left neighbour is compared with
// the golden gradient_rows.
//   P = 1: a region's slices stream back to back; the whole window is compared at its end.
//   P > 1: the rays of other PEs change between slices (migration is the array's), so each
//          slice starts from the golden buffer and its owned rays are compared after it; rays
//          the PE does not own must come back untouched.
// A last pass without stalls checks that the double-buffered banks overlap: the frame takes no
// more than the sum over slices of max(load, rays), plus a few clocks of drain per slice.
#include <algorithm>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "axis_bench.h"
#include "hls/golden/engine.h"
#include "host/registers.h"
#include "reference/frame.h"
#include MODEL_HEADER

namespace {

using namespace erp;

constexpr int kRayBits = PE_RAY_BITS;  // the buffer bank's address width (MAX_RAYS)
constexpr int kMaxSide = PE_MAX_SIDE;  // MAX_COLUMNS and MAX_ROWS as verilated
// A slice's end waits for its last ray to leave the compositor (the gate and compositor
// stages, the buffer read); the first ray of a frame crosses the whole pipeline.
constexpr long long kDrainClocks = 8, kLatencyClocks = 100;
constexpr long long kMaxLoad = 32 * 32;  // a slice of the 32^3 views, this PE's share at P = 1
// Gradients on the links and in the planes: exact central differences of voxel_bits data.
constexpr int kGradientBits = hw::kDefaultFormats.voxel_bits + 2;
constexpr std::size_t kGradientWords = (3 * kGradientBits + 31) / 32;

struct View {
  std::string name;
  SceneRequest request;
  Order order = Order::kBackToFront;
  Shading shading = Shading::kPhong;
};

struct Slice {
  int region = 0, z = 0;
  std::vector<rtl::Words> rays;  // this PE's, then the end beat
  std::vector<std::size_t> owned;
};

class PeBench {
 public:
  PeBench(const rtl::BenchOptions& options) : options_(options), rng_(options.seed) {}

  // Renders the view's frame through the PE and the golden engine; false on a mismatch.
  bool run_view(const View& view, double valid, long long* frame_cycles = nullptr,
                long long* bound_cycles = nullptr) {
    rtl::Harness<MODEL> h(options_);
    MODEL& m = *h.model;
    const Scene scene = load_scene(view.request);
    ThreadPool pool(1);
    RenderOptions options;
    options.order = view.order;
    options.shading = view.shading;
    const FrameSetup setup = prepare_frame(scene, options, pool);
    const hw::Formats& f = hw::kDefaultFormats;
    const hw::FrameRegisters regs = host::make_registers(setup.plan, setup.camera, options, f);
    const auto tables = host::make_tables(setup.tf, options.phong, f);
    const hw::VoxelMemory volume = host::quantise_volume(setup.volume, f);
    hw::FrameEngine engine(regs, *tables, volume);
    const int nx = regs.dims[0], ny = regs.dims[1];
    if (nx > kMaxSide * PE_P || ny > kMaxSide) {
      std::printf("%s: FAIL: %s is %dx%d, beyond the verilated banks\n", BENCH_NAME,
                  view.name.c_str(), nx, ny);
      return false;
    }
    const int columns = (nx - PE_ID + PE_P - 1) / PE_P;

    m.ap_rst_n = 0;
    m.own_TVALID = m.left_TVALID = m.right_TVALID = m.right_gradients_TVALID = 0;
    m.rays_TVALID = 0;
    m.gradients_TREADY = 0;
    m.buffer_select = 1;
    m.buffer_we = 0;
    m.table_we = 0;
    h.reset();
    m.nx = nx, m.ny = ny, m.columns = columns;
    m.front_to_back = regs.front_to_back;
    m.termination_opacity = regs.termination_opacity;
    const hw::ShaderRegisters& shader = regs.shader;
    m.phong = shader.phong;
    m.light_x = shader.light[0], m.light_y = shader.light[1], m.light_z = shader.light[2];
    m.anisotropy_x = shader.anisotropy[0], m.anisotropy_y = shader.anisotropy[1];
    m.anisotropy_z = shader.anisotropy[2];
    m.fade_length = static_cast<std::uint64_t>(shader.fade_length);
    for (const rtl::TableWrite& w : rtl::shader_table_writes(*tables)) {
      m.table_we = 1, m.table_select = w.reflectance, m.table_address = w.address;
      m.table_data = w.data;
      h.tick();
    }
    m.table_we = 0;

    // Every slice of the frame in processing order: its columns and this PE's rays.
    std::deque<std::uint16_t> own_words, left_words, right_words;
    std::deque<rtl::Words> right_gradients, gradients;  // in from the right, out to the left
    std::vector<Slice> slices;
    // The double-buffered schedule: a slice's rays run while the next slice loads.
    long long bound = 0, last_rays = 0;
    for (int step = 0; step < engine.regions(); ++step) {
      const int region = engine.region_at(step);
      const hw::RegionRegisters& r = regs.regions[region];
      hw::AxisStepper sx(r.step_x), sy(r.step_y);
      for (int n = 0; n < engine.slice_count(region); ++n) {
        Slice s;
        s.region = region;
        s.z = engine.slice_at(region, n);
        if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
        hw::SliceWork work;
        hw::prepare_slice(r, sx, sy, f, s.z, work);
        const std::uint16_t* v = volume.slice(s.z);
        if (shader.phong) gradients_of(volume, s.z, work);
        for (int lx = 0; lx < columns; ++lx) {
          const int x = lx * PE_P + PE_ID;
          for (int y = 0; y < ny; ++y) {
            const std::size_t i = static_cast<std::size_t>(y) * nx + x;
            own_words.push_back(v[i]);
            right_words.push_back(x + 1 < nx ? v[i + 1] : 0);
            if (!shader.phong) continue;
            left_words.push_back(x > 0 ? v[i - 1] : 0);
            right_gradients.push_back(x + 1 < nx ? gradient_word(work, i + 1) : gradient_word());
            gradients.push_back(gradient_word(work, i));
          }
        }
        for (int ky = work.y_first; ky <= work.y_last; ++ky) {
          for (int kx = work.x_first; kx <= work.x_last; ++kx) {
            const hw::AxisPosition& px = work.x[static_cast<std::size_t>(kx)];
            const int base = std::min(px.weighted >> f.weight_bits, nx - 2);
            if (base % PE_P != PE_ID) continue;
            const std::size_t ray = static_cast<std::size_t>(ky) * r.x.count + kx;
            s.owned.push_back(ray);
            s.rays.push_back(
                ray_beat(px.weighted, work.y[static_cast<std::size_t>(ky)].weighted, false, ray));
          }
        }
        s.rays.push_back(ray_beat(0, 0, true, 0));
        const long long load = static_cast<long long>(columns) * ny;
        bound += std::max(load, last_rays) + kDrainClocks;
        last_rays = static_cast<long long>(s.rays.size());
        slices.push_back(std::move(s));
      }
    }
    bound += last_rays + kLatencyClocks;
    // The stencil's z neighbours are the slices before and after in processing order: the
    // frame must run through the volume's whole depth, one way.
    const bool descending = slices.size() > 1 && slices[1].z < slices[0].z;
    for (std::size_t k = 0; k < slices.size(); ++k) {
      const int z = descending ? regs.dims[2] - 1 - static_cast<int>(k) : static_cast<int>(k);
      if (slices.size() != static_cast<std::size_t>(regs.dims[2]) || slices[k].z != z) {
        std::printf("%s: FAIL: %s: the frame's slices are not the volume's depth in order\n",
                    BENCH_NAME, view.name.c_str());
        return false;
      }
    }
    m.slices = static_cast<std::uint32_t>(slices.size());
    m.descending = descending;

    std::mt19937_64& rng = rng_;
    std::uniform_real_distribution<double> coin(0, 1);
    std::deque<rtl::Words> rays;
    long long cycles = 0, done = 0, gradient_beats = 0, gradient_mismatches = 0;
    // Clocks the PE until `target` slices are done, feeding every stream under random stalls.
    auto run_until = [&](long long target) {
      const long long limit = cycles + 4000000;
      m.buffer_select = 0;
      rtl::SimulationTimer timer(h.result);
      while (static_cast<long long>(m.slices_done) < target) {
        if (cycles > limit) return false;
        m.own_TVALID = !own_words.empty() && coin(rng) < valid;
        if (m.own_TVALID) m.own_TDATA = own_words.front();
        m.right_TVALID = !right_words.empty() && coin(rng) < valid;
        if (m.right_TVALID) m.right_TDATA = right_words.front();
        m.left_TVALID = !left_words.empty() && coin(rng) < valid;
        if (m.left_TVALID) m.left_TDATA = left_words.front();
        m.right_gradients_TVALID = !right_gradients.empty() && coin(rng) < valid;
        if (m.right_gradients_TVALID) {
          rtl::write_port(m.right_gradients_TDATA, right_gradients.front());
        }
        m.gradients_TREADY = coin(rng) < valid;
        m.rays_TVALID = !rays.empty() && coin(rng) < valid;
        if (m.rays_TVALID) rtl::write_port(m.rays_TDATA, rays.front());
        m.eval();
        const bool own = m.own_TVALID && m.own_TREADY, right = m.right_TVALID && m.right_TREADY;
        const bool ray = m.rays_TVALID && m.rays_TREADY;
        const bool left = m.left_TVALID && m.left_TREADY;
        const bool right_gradient = m.right_gradients_TVALID && m.right_gradients_TREADY;
        if (m.gradients_TVALID && m.gradients_TREADY) {
          const rtl::Words got = rtl::read_port(m.gradients_TDATA, kGradientWords);
          ++gradient_beats;
          if (gradients.empty() || got != gradients.front()) {
            if (gradient_mismatches++ < 5) {
              std::printf("%s: %s: gradient %lld is %s, not %s\n", BENCH_NAME, view.name.c_str(),
                          gradient_beats - 1, hex(got).c_str(),
                          gradients.empty() ? "(none)" : hex(gradients.front()).c_str());
            }
          }
          if (!gradients.empty()) gradients.pop_front();
        }
        h.tick();
        ++cycles;
        if (own) own_words.pop_front();
        if (right) right_words.pop_front();
        if (ray) rays.pop_front();
        if (left) left_words.pop_front();
        if (right_gradient) right_gradients.pop_front();
      }
      m.own_TVALID = m.left_TVALID = m.right_TVALID = m.right_gradients_TVALID = 0;
      m.rays_TVALID = 0;
      m.gradients_TREADY = 0;
      m.buffer_select = 1;
      return true;
    };
    const std::size_t window_words = (5 * f.accum_bits + 31) / 32;
    auto load_buffer = [&](const hw::RegionRegisters& r) {
      const hw::Rgba16* buffer = engine.buffer();
      const std::uint32_t* front = engine.in_front();
      for (std::size_t i = 0; i < static_cast<std::size_t>(r.x.count) * r.y.count; ++i) {
        m.buffer_we = 1;
        m.buffer_address = static_cast<std::uint32_t>(i);
        rtl::write_port(m.buffer_wdata, buffer_word(buffer[i], front ? front[i] : 0));
        h.tick();
      }
      m.buffer_we = 0;
    };
    auto read_ray = [&](std::size_t i) {
      m.buffer_address = static_cast<std::uint32_t>(i);
      h.tick();
      m.eval();
      return rtl::read_port(m.buffer_rdata, window_words);
    };
    long long beats = 0, mismatches = 0;
    auto compare = [&](std::size_t ray, const rtl::Words& want, const char* what, int z) {
      ++beats;
      const rtl::Words got = read_ray(ray);
      if (got == want) return;
      if (mismatches++ < 5) {
        std::printf("%s: %s: %s ray %zu after slice %d is %s, not %s\n", BENCH_NAME,
                    view.name.c_str(), what, ray, z, hex(got).c_str(), hex(want).c_str());
      }
    };

    std::size_t at = 0;
    for (int step = 0; step < engine.regions(); ++step) {
      const int region = engine.region_at(step);
      const hw::RegionRegisters& r = regs.regions[region];
      const std::size_t window = static_cast<std::size_t>(r.x.count) * r.y.count;
      if (window > (std::size_t{1} << kRayBits)) {
        std::printf("%s: FAIL: %s: a window of %zu rays is beyond the bank\n", BENCH_NAME,
                    view.name.c_str(), window);
        return false;
      }
      engine.begin_region(region);
      if (PE_P == 1) load_buffer(r);
      std::size_t first = at;
      for (int n = 0; n < engine.slice_count(region); ++n, ++at) {
        Slice& s = slices[at];
        hw::SliceWork work;
        // The golden slice: stepped afresh, as the PE's rays were.
        hw::AxisStepper sx(r.step_x), sy(r.step_y);
        for (int k = 0; k < n; ++k) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
        hw::prepare_slice(r, sx, sy, f, s.z, work);
        if (shader.phong) gradients_of(volume, s.z, work);
        if (PE_P > 1) load_buffer(r);
        const std::vector<hw::Rgba16> before(engine.buffer(), engine.buffer() + window);
        engine.composite(work, 0, static_cast<int>(work.rows()));
        rays.insert(rays.end(), s.rays.begin(), s.rays.end());
        if (PE_P == 1) continue;
        if (!run_until(++done)) return timeout(view);
        const std::uint32_t* front = engine.in_front();
        std::vector<bool> owned(window, false);
        for (std::size_t ray : s.owned) owned[ray] = true;
        for (std::size_t ray = 0; ray < window; ++ray) {
          const hw::Rgba16& want = owned[ray] ? engine.buffer()[ray] : before[ray];
          compare(ray, buffer_word(want, front ? front[ray] : 0), owned[ray] ? "owned" : "other",
                  s.z);
        }
      }
      if (PE_P == 1) {
        done += static_cast<long long>(at - first);
        if (!run_until(done)) return timeout(view);
        const std::uint32_t* front = engine.in_front();
        for (std::size_t ray = 0; ray < window; ++ray) {
          compare(ray, buffer_word(engine.buffer()[ray], front ? front[ray] : 0), "window",
                  slices[at - 1].z);
        }
      }
      engine.end_region();
    }
    if (!gradients.empty()) {
      std::printf("%s: %s: %zu gradients never left the PE\n", BENCH_NAME, view.name.c_str(),
                  gradients.size());
      gradient_mismatches += static_cast<long long>(gradients.size());
    }
    beats += gradient_beats;
    mismatches += gradient_mismatches;
    std::printf(
        "%s: %s: %zu slices, %lld rays and %lld gradients compared in %lld clocks, %lld "
        "mismatches\n",
        BENCH_NAME, view.name.c_str(), slices.size(), beats - gradient_beats, gradient_beats,
        cycles, mismatches);
    result_.beats += beats, result_.mismatches += mismatches, result_.cycles += h.result.cycles;
    result_.seconds += h.result.seconds;
    if (frame_cycles) *frame_cycles = cycles;
    if (bound_cycles) *bound_cycles = bound;
    return mismatches == 0;
  }

  rtl::BenchResult& result() { return result_; }

 private:
  static std::string hex(const rtl::Words& w) {
    std::string s;
    for (std::size_t i = w.size(); i-- > 0;) {
      char part[12];
      std::snprintf(part, sizeof part, "%08x", w[i]);
      s += part;
    }
    return s;
  }
  static void gradients_of(const hw::VoxelMemory& volume, int z, hw::SliceWork& work) {
    const std::size_t n = static_cast<std::size_t>(volume.dims[0]) * volume.dims[1];
    work.gx.resize(n);
    work.gy.resize(n);
    work.gz.resize(n);
    hw::gradient_rows(volume, z, 0, volume.dims[1], work);
  }
  // A gradient as the PE's links carry it: x, y, z in kGradientBits each.
  static rtl::Words gradient_word(const hw::SliceWork& work, std::size_t i) {
    const std::uint32_t mask = (1u << kGradientBits) - 1;
    return fit(rtl::pack({static_cast<std::uint32_t>(work.gx[i]) & mask,
                          static_cast<std::uint32_t>(work.gy[i]) & mask,
                          static_cast<std::uint32_t>(work.gz[i]) & mask},
                         kGradientBits),
               kGradientWords);
  }
  static rtl::Words gradient_word() { return rtl::Words(kGradientWords, 0); }
  static rtl::Words fit(rtl::Words w, std::size_t words) {
    w.resize(words);
    return w;
  }
  static rtl::Words ray_beat(std::int32_t x, std::int32_t y, bool end, std::size_t ray) {
    rtl::Words w(3, 0);
    w[0] = static_cast<std::uint32_t>(x);
    w[1] = static_cast<std::uint32_t>(y);
    const std::uint64_t high = (end ? 1u : 0u) | (static_cast<std::uint64_t>(ray) << 1);
    w[2] = static_cast<std::uint32_t>(high);
    return w;
  }
  // As wide as the bank's data port.
  static rtl::Words buffer_word(const hw::Rgba16& c, std::uint32_t front) {
    const int bits = hw::kDefaultFormats.accum_bits;
    return fit(rtl::pack({c.r, c.g, c.b, c.a, front}, bits), (5 * bits + 31) / 32);
  }
  bool timeout(const View& view) {
    std::printf("%s: FAIL: %s: the PE stopped (no slice done in 4M clocks)\n", BENCH_NAME,
                view.name.c_str());
    ++result_.mismatches;
    return false;
  }

  rtl::BenchOptions options_;
  std::mt19937_64 rng_;
  rtl::BenchResult result_;
};

}  // namespace

int main(int argc, char** argv) {
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, BENCH_NAME);
  std::printf("%s: PE %d of %d\n", BENCH_NAME, PE_ID, PE_P);
  std::vector<View> views;
  SceneRequest checker;
  checker.phantom = "checker:32";
  views.push_back(
      {"checker:32 paper view b2f, unshaded", checker, Order::kBackToFront, Shading::kNone});
  views.push_back({"checker:32 paper view b2f", checker, Order::kBackToFront});
  views.push_back({"checker:32 paper view f2b", checker, Order::kFrontToBack});
  SceneRequest side = checker;
  side.eye = Vec3{-20, 14, 12};
  views.push_back({"checker:32 beyond -x f2b", side, Order::kFrontToBack});
  const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  PeBench bench(options);
  if (std::filesystem::exists(ch2)) {
    SceneRequest mri;
    mri.volume_path = ch2;
    mri.crop = std::array<int, 6>{74, 92, 74, 32, 32, 32};
    mri.eye = Vec3{15.5, 15.5, -10};
    views.push_back({"Colin27 crop f2b", mri, Order::kFrontToBack});
    views.push_back({"Colin27 crop b2f, unshaded", mri, Order::kBackToFront, Shading::kNone});
  } else {
    std::printf("%s: FAIL: %s missing (install mricron-data)\n", BENCH_NAME, ch2.c_str());
    ++bench.result().mismatches;
  }
  bool ok = true;
  for (const View& v : views) ok = bench.run_view(v, options.valid_probability) && ok;
  // Without stalls the slots must hide loading and the gradient unit behind the rays: per slice
  // max(load, rays), once the first slices are in (shaded, the stencil of slice 0 waits for
  // slice 1 and runs a pass of its own).
  for (int shaded = 0; shaded < 2; ++shaded) {
    long long cycles = 0, bound = 0;
    ok = bench.run_view(views[shaded], 1.0, &cycles, &bound) && ok;
    if (shaded) bound += 2 * kMaxLoad;
    std::printf("%s: %s without stalls: %lld clocks, bound %lld%s\n", BENCH_NAME,
                views[shaded].name.c_str(), cycles, bound,
                PE_P == 1 ? "" : " (not held: slices run one at a time here)");
    if (PE_P == 1 && cycles > bound) {
      std::printf("%s: FAIL: the column banks do not overlap loading with sampling\n", BENCH_NAME);
      ++bench.result().mismatches;
    }
  }
  return rtl::verdict(BENCH_NAME, bench.result()) == 0 && ok ? 0 : 1;
}
