// The array's RTL (distributor, P PEs with their ray steppers, the ring links of voxel columns,
// gradient planes and migrating ray columns) against the golden FrameEngine over whole frames,
// shaded and unshaded, back to front and front to back. The bench writes the region registers,
// starts the frame (ap_ctrl_hs) and plays the slice path (each slice row by row, P voxels a
// beat). Within a region the slices stream back to back and the PEs move the ray columns that
// change owner between slices themselves, over one hop or several. The PEs' resample lanes
// clear the first window and then merge (back to front) or split (front to back: the opacity
// in front of each ray of the next region) each region's window into the next, with the old
// columns they tap arriving over the ring. The slice barrier
// (slices_allowed) holds the PEs at every region's end: every window ray must then equal the
// golden one in the PE that owns its column on the last slice (front to back: the region's
// part and the opacity in front of it), and back to front the last window is the baseplane.
// Front to back the array's combine unit then merges the parts from the back, fed column by
// column under random stalls, into the golden baseplane. Then, without stalls, one PE must keep to
// the overlapped schedule: per slice max(load, rays) and a few clocks of drain, so the column
// banks' slots hide the load and the gradient unit, and per region its lane's walk (three old
// columns down every new one back to front).
#include <algorithm>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "array_layout.h"
#include "axis_bench.h"
#include "bench_scenes.h"
#include "hls/golden/engine.h"
#include "host/registers.h"
#include "reference/frame.h"
#include MODEL_HEADER

namespace {

using namespace erp;

constexpr int P = ARRAY_P;
// The buffer bank's six memories (ray_bank.sv): a window's address bits in one of them, and a
// buffer address (region half, row parity, column mod 3, then those bits).
constexpr int kMaxRays = ARRAY_MAX_RAYS, kMaxWindow = 256;
constexpr int kMemoryBits = rtl::bank_memory_bits(kMaxRays, kMaxWindow);
constexpr int kAddressBits = kMemoryBits + 4;
constexpr int kMaxSide = ARRAY_MAX_SIDE;  // MAX_COLUMNS and MAX_ROWS as verilated
constexpr int kWordWidth = 5 * hw::kDefaultFormats.accum_bits;
// A slice's end waits for its last ray to leave the compositor; the first ray of a frame
// crosses the whole pipeline; shaded, the stencil of slice 0 waits for slice 1 to arrive.
constexpr long long kDrainClocks = 8, kLatencyClocks = 200;
constexpr int kMaxRegions = 16;  // the region registers as verilated

struct View {
  std::string name;
  SceneRequest request;
  Order order = Order::kBackToFront;
  Shading shading = Shading::kPhong;
};

struct Slice {
  int z = 0;
  std::vector<std::vector<std::size_t>> owned;  // per PE: the rays it owns
};

using rtl::get_bits;
using rtl::put_bits;
using rtl::words_of;

std::string hex(const rtl::Words& w) {
  std::string s;
  for (std::size_t i = w.size(); i-- > 0;) {
    char part[12];
    std::snprintf(part, sizeof part, "%08x", w[i]);
    s += part;
  }
  return s;
}

// Whole window columns belong to the PE of their footprint's base column (inside the volume
// clamped to nx - 2); outside the volume the interleave simply continues.
int owner_of(const hw::AxisPosition& x, int nx) {
  return rtl::column_owner(x, nx, P, hw::kDefaultFormats.weight_bits);
}

// A compositing-buffer word: r, g, b, a, then the opacity in front.
rtl::Words buffer_word(const hw::Rgba16& c, std::uint32_t front) {
  rtl::Words w = rtl::pack({c.r, c.g, c.b, c.a, front}, hw::kDefaultFormats.accum_bits);
  w.resize(words_of(kWordWidth));
  return w;
}

// Ray `ray` (row-major) of a window `columns` wide, in the bank's half `half`.
rtl::Words buffer_address(int half, std::size_t ray, int columns) {
  const int kx = static_cast<int>(ray % static_cast<std::size_t>(columns));
  const int ky = static_cast<int>(ray / static_cast<std::size_t>(columns));
  return rtl::buffer_address(kMemoryBits, half, kx, ky, columns);
}

// One PE's resample lane filling window `to` (all of it: the PE owns every column) from `from`
// (the frame's start: clearing it). Per new column: finding it, then one new ray a clock (after
// one more row pair to start a merge's walk), and the filter's drain.
long long lane_clocks(const hw::RegionRegisters* from, const hw::RegionRegisters& to) {
  constexpr long long kPerColumn = 6, kClearPerColumn = 2;
  const long long rows = to.y.count;
  if (!from) return to.x.count * (rows + kClearPerColumn) + 1;
  return to.x.count * (rows + 1 + kPerColumn) + 1;
}

class ArrayBench {
 public:
  explicit ArrayBench(const rtl::BenchOptions& options) : options_(options), rng_(options.seed) {}

  // Renders the view's frame through the array and the golden engine; false on a mismatch.
  // `valid` is the probability that a stream offers its next beat in a cycle.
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
    if ((nx + P - 1) / P > kMaxSide || ny > kMaxSide) {
      std::printf("%s: FAIL: %s is %dx%d, beyond the verilated banks\n", BENCH_NAME,
                  view.name.c_str(), nx, ny);
      return fail();
    }

    m.ap_rst_n = 0;
    m.window_TVALID = 0;
    m.slice_TVALID = 0;
    m.ap_start = 0;
    m.region_we = 0;
    m.slices_allowed = 0;
    m.link_fault = 0;
    m.buffer_select = 1;
    m.buffer_we = 0;
    m.table_we = 0;
    m.combine_start = 0;
    m.behind_TVALID = m.front_TVALID = 0;
    m.combined_TREADY = 0;
    h.reset();
    m.nx = nx, m.ny = ny;
    m.front_to_back = regs.front_to_back;
    m.termination_opacity = regs.termination_opacity;
    const hw::ShaderRegisters& shader = regs.shader;
    m.phong = shader.phong;
    m.light_x = shader.light[0], m.light_y = shader.light[1], m.light_z = shader.light[2];
    m.anisotropy_x = shader.anisotropy[0], m.anisotropy_y = shader.anisotropy[1];
    m.anisotropy_z = shader.anisotropy[2];
    m.fade_reciprocal = static_cast<std::uint64_t>(shader.fade_reciprocal);
    for (const rtl::TableWrite& w : rtl::shader_table_writes(*tables)) {
      m.table_we = 1, m.table_select = w.reflectance, m.table_address = w.address;
      m.table_data = w.data;
      h.tick();
    }
    m.table_we = 0;
    // The regions in processing order, as the PEs step them.
    if (engine.regions() > kMaxRegions) {
      std::printf("%s: FAIL: %s has %d regions, beyond the registers\n", BENCH_NAME,
                  view.name.c_str(), engine.regions());
      return fail();
    }
    m.regions = static_cast<std::uint32_t>(engine.regions());
    for (int step = 0; step < engine.regions(); ++step) {
      const hw::RegionRegisters& r = regs.regions[engine.region_at(step)];
      const auto fields = rtl::region_fields(r, engine.slice_count(engine.region_at(step)));
      for (int field = 0; field < rtl::kRegionFields; ++field) {
        m.region_we = 1, m.region_address = step, m.region_field = field;
        m.region_data = static_cast<std::uint64_t>(fields[static_cast<std::size_t>(field)]);
        h.tick();
      }
    }
    m.region_we = 0;
    m.ap_start = 1;
    h.tick();
    m.ap_start = 0;

    // Every slice of the frame in processing order: its beats on the slice path and each PE's
    // rays. The overlapped schedule of PE 0: a slice's rays run while the next slice loads.
    std::deque<rtl::Words> beats_in;
    std::deque<std::uint32_t> windows_in;  // each slice's row window, a beat a slice
    std::vector<Slice> slices;
    const long long load = static_cast<long long>((nx + P - 1) / P) * ny;
    long long bound = kLatencyClocks + (shader.phong ? 2 * load : 0), last_rays = 0;
    for (int step = 0; step < engine.regions(); ++step) {
      const int region = engine.region_at(step);
      const hw::RegionRegisters& r = regs.regions[region];
      bound += lane_clocks(step == 0 ? nullptr : &regs.regions[engine.region_at(step - 1)], r);
      hw::AxisStepper sx(r.step_x), sy(r.step_y);
      for (int n = 0; n < engine.slice_count(region); ++n) {
        Slice s;
        s.z = engine.slice_at(region, n);
        s.owned.resize(P);
        if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
        hw::SliceWork work;
        hw::prepare_slice(r, sx, sy, f, s.z, work);
        const std::uint16_t* v = volume.slice(s.z);
        windows_in.push_back(static_cast<std::uint32_t>(ny) << 16);  // the whole slice
        for (int y = 0; y < ny; ++y) {
          for (int x0 = 0; x0 < nx; x0 += P) {
            rtl::Words beat(words_of(16 * P), 0);
            for (int p = 0; p < P && x0 + p < nx; ++p) {
              put_bits(beat, 16 * p, {v[static_cast<std::size_t>(y) * nx + x0 + p]}, 16);
            }
            beats_in.push_back(beat);
          }
        }
        for (int ky = work.y_first; ky <= work.y_last; ++ky) {
          for (int kx = work.x_first; kx <= work.x_last; ++kx) {
            const hw::AxisPosition& px = work.x[static_cast<std::size_t>(kx)];
            const int owner = owner_of(px, nx);
            s.owned[owner].push_back(static_cast<std::size_t>(ky) * r.x.count + kx);
          }
        }
        bound += std::max(load, last_rays) + kDrainClocks;
        last_rays = static_cast<long long>(s.owned[0].size()) + 1;  // and the end beat
        slices.push_back(std::move(s));
      }
    }
    bound += last_rays;
    // The stencil's z neighbours are the slices before and after in processing order: the
    // frame must run through the volume's whole depth, one way.
    const bool descending = slices.size() > 1 && slices[1].z < slices[0].z;
    for (std::size_t k = 0; k < slices.size(); ++k) {
      const int z = descending ? regs.dims[2] - 1 - static_cast<int>(k) : static_cast<int>(k);
      if (slices.size() != static_cast<std::size_t>(regs.dims[2]) || slices[k].z != z) {
        std::printf("%s: FAIL: %s: the frame's slices are not the volume's depth in order\n",
                    BENCH_NAME, view.name.c_str());
        return fail();
      }
    }
    m.slices = static_cast<std::uint32_t>(slices.size());
    m.descending = descending;

    std::mt19937_64& rng = rng_;
    std::uniform_real_distribution<double> coin(0, 1);
    long long cycles = 0, done = 0;
    auto slowest = [&] {
      const rtl::Words d = rtl::read_port(m.slices_done, words_of(32 * P));
      long long least = d[0];
      for (int p = 1; p < P; ++p)
        least = std::min<long long>(least, d[static_cast<std::size_t>(p)]);
      return least;
    };
    // Clocks the array until every PE has done `target` slices, under random stalls.
    auto run_until = [&](long long target) {
      const long long limit = cycles + 4000000;
      m.buffer_select = 0;
      m.slices_allowed = static_cast<std::uint32_t>(target);
      rtl::SimulationTimer timer(h.result);
      while (slowest() < target) {
        if (cycles > limit) return false;
        m.window_TVALID = !windows_in.empty() && coin(rng) < valid;
        if (m.window_TVALID) m.window_TDATA = windows_in.front();
        m.slice_TVALID = !beats_in.empty() && coin(rng) < valid;
        if (m.slice_TVALID) rtl::write_port(m.slice_TDATA, beats_in.front());
        m.eval();
        const bool window = m.window_TVALID && m.window_TREADY;
        const bool beat = m.slice_TVALID && m.slice_TREADY;
        h.tick();
        ++cycles;
        if (window) windows_in.pop_front();
        if (beat) beats_in.pop_front();
      }
      m.window_TVALID = 0;
      m.slice_TVALID = 0;
      m.buffer_select = 1;
      return true;
    };
    // Ray i of every PE's bank, in the region's half.
    auto read_rays = [&](int half, std::size_t i, int columns) {
      rtl::Words address(words_of(kAddressBits * P), 0);
      for (int p = 0; p < P; ++p) {
        put_bits(address, kAddressBits * p, buffer_address(half, i, columns), kAddressBits);
      }
      rtl::write_port(m.buffer_address, address);
      for (int clock = 0; clock < rtl::kBufferReadClocks; ++clock) h.tick();
      m.eval();
      return rtl::read_port(m.buffer_rdata, words_of(kWordWidth * P));
    };
    long long compared = 0, mismatches = 0;
    // Every PE's ray `ray`: `want_of(p)` is what PE p must hold (nothing: anything).
    auto compare = [&](int half, std::size_t ray, int columns, const auto& want_of, int z) {
      const rtl::Words all = read_rays(half, ray, columns);
      for (int p = 0; p < P; ++p) {
        const auto [want, what] = want_of(p);
        if (want.empty()) continue;  // not this PE's ray
        ++compared;
        const rtl::Words got = get_bits(all, kWordWidth * p, kWordWidth);
        if (got == want) continue;
        if (mismatches++ < 5) {
          std::printf("%s: %s: PE %d's %s ray %zu after slice %d is %s, not %s\n", BENCH_NAME,
                      view.name.c_str(), p, what, ray, z, hex(got).c_str(), hex(want).c_str());
        }
      }
    };

    std::size_t at = 0;
    // Front to back: each region's part, column by column (as it lies in DRAM).
    std::vector<std::vector<hw::Rgba16>> parts(static_cast<std::size_t>(engine.regions()));
    for (int step = 0; step < engine.regions(); ++step) {
      const int region = engine.region_at(step);
      const hw::RegionRegisters& r = regs.regions[region];
      const std::size_t window = static_cast<std::size_t>(r.x.count) * r.y.count;
      const std::size_t in_one_memory =
          static_cast<std::size_t>((r.x.count + 2) / 3) * ((r.y.count + 1) / 2);
      if (window > static_cast<std::size_t>(kMaxRays) || r.x.count > kMaxWindow ||
          r.y.count > kMaxWindow || in_one_memory > (std::size_t{1} << kMemoryBits)) {
        std::printf("%s: FAIL: %s: a window of %zu rays is beyond the bank\n", BENCH_NAME,
                    view.name.c_str(), window);
        return fail();
      }
      engine.begin_region(region);
      const std::size_t first = at;
      std::vector<int> last_owner(static_cast<std::size_t>(r.x.count), 0);
      hw::AxisStepper sx(r.step_x), sy(r.step_y);
      for (int n = 0; n < engine.slice_count(region); ++n, ++at) {
        Slice& s = slices[at];
        hw::SliceWork work;
        if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
        hw::prepare_slice(r, sx, sy, f, s.z, work);
        if (shader.phong) {
          const std::size_t voxels = static_cast<std::size_t>(nx) * ny;
          work.gx.resize(voxels);
          work.gy.resize(voxels);
          work.gz.resize(voxels);
          hw::gradient_rows(volume, s.z, 0, ny, work);
        }
        engine.composite(work, 0, static_cast<int>(work.rows()));
        for (int kx = 0; kx < r.x.count; ++kx) {
          last_owner[static_cast<std::size_t>(kx)] =
              owner_of(work.x[static_cast<std::size_t>(kx)], nx);
        }
      }
      done += static_cast<long long>(at - first);
      if (!run_until(done)) {
        // Where each PE stands: slices done, and columns that had to move past a neighbour.
        const rtl::Words d = rtl::read_port(m.slices_done, words_of(32 * P));
        const rtl::Words far = rtl::read_port(m.far_migrations, words_of(32 * P));
        for (int p = 0; p < P; ++p) {
          std::printf("%s: %s: PE %d stopped after %u slices, %u columns past a neighbour\n",
                      BENCH_NAME, view.name.c_str(), p, d[static_cast<std::size_t>(p)],
                      far[static_cast<std::size_t>(p)]);
        }
        return timeout(view);
      }
      const std::uint32_t* front = engine.in_front();
      for (std::size_t ray = 0; ray < window; ++ray) {
        const int owner = last_owner[ray % static_cast<std::size_t>(r.x.count)];
        const rtl::Words want = buffer_word(engine.buffer()[ray], front ? front[ray] : 0);
        compare(
            step & 1, ray, r.x.count,
            [&](int p) { return std::make_pair(p == owner ? want : rtl::Words{}, "owned"); },
            slices[at - 1].z);
      }
      if (regs.front_to_back) {
        parts[static_cast<std::size_t>(region)] = by_columns(engine.buffer(), r);
      }
      engine.end_region();
    }
    if (regs.front_to_back &&
        !combine(h, regs, parts, engine.finish(), valid, cycles, compared, mismatches)) {
      return fail();
    }
    // The frame is done: ap_done was pulsed and the array is idle.
    for (int i = 0; i < 4 && !m.ap_idle; ++i) h.tick();
    if (!m.ap_idle) {
      std::printf("%s: %s: the array is not idle after the frame\n", BENCH_NAME, view.name.c_str());
      ++mismatches;
    }
    // Columns whose next owner is not a neighbour cross several links.
    const rtl::Words far = rtl::read_port(m.far_migrations, words_of(32 * P));
    long long far_columns = 0;
    for (int p = 0; p < P; ++p) far_columns += far[static_cast<std::size_t>(p)];
    const rtl::Words links = rtl::read_port(m.link_words, words_of(64 * P));
    long long link_words = 0;
    for (int p = 0; p < P; ++p) {
      link_words +=
          static_cast<long long>(links[2 * p]) | (static_cast<long long>(links[2 * p + 1]) << 32);
    }
    // Every voxel crosses two links (one with Phong off) and every gradient one.
    const long long voxels =
        static_cast<long long>(nx) * ny * static_cast<long long>(slices.size());
    const long long want_links = voxels * (shader.phong ? 3 : 1);
    if (link_words != want_links) {
      std::printf("%s: %s: %lld words crossed the ring, not %lld\n", BENCH_NAME, view.name.c_str(),
                  link_words, want_links);
      ++mismatches;
    }
    std::printf(
        "%s: %s: %zu slices, %lld rays compared in %lld clocks, %lld words over the ring, "
        "%lld columns moved past a neighbour, %lld mismatches\n",
        BENCH_NAME, view.name.c_str(), slices.size(), compared, cycles, link_words, far_columns,
        mismatches);
    result_.beats += compared, result_.mismatches += mismatches;
    result_.cycles += h.result.cycles, result_.seconds += h.result.seconds;
    if (frame_cycles) *frame_cycles = cycles;
    if (bound_cycles) *bound_cycles = bound;
    return mismatches == 0;
  }

  rtl::BenchResult& result() { return result_; }

 private:
  static std::vector<hw::Rgba16> by_columns(const hw::Rgba16* rays, const hw::RegionRegisters& r) {
    std::vector<hw::Rgba16> out;
    out.reserve(static_cast<std::size_t>(r.x.count) * r.y.count);
    for (int kx = 0; kx < r.x.count; ++kx) {
      for (int ky = 0; ky < r.y.count; ++ky) {
        out.push_back(rays[static_cast<std::size_t>(ky) * r.x.count + kx]);
      }
    }
    return out;
  }

  // The array's combine unit from the back over the (golden) parts, column by column, each
  // boundary's result the next one's back part, under random stalls on its three streams: the
  // last result must be the golden baseplane. False if the unit stops.
  bool combine(rtl::Harness<MODEL>& h, const hw::FrameRegisters& regs,
               const std::vector<std::vector<hw::Rgba16>>& parts, const hw::RayWindow& baseplane,
               double valid, long long& cycles, long long& compared, long long& mismatches) {
    MODEL& m = *h.model;
    const int bits = regs.formats.accum_bits;
    std::uniform_real_distribution<double> coin(0, 1);
    std::vector<hw::Rgba16> behind = parts.back();
    for (int i = static_cast<int>(parts.size()) - 1; i >= 1; --i) {
      const std::vector<hw::Rgba16>& front = parts[static_cast<std::size_t>(i - 1)];
      std::vector<hw::Rgba16> combined;
      m.combine_region = static_cast<std::uint32_t>(i);
      m.combine_start = 1;
      h.tick();
      m.combine_start = 0;
      ++cycles;
      std::size_t sent_behind = 0, sent_front = 0;
      const long long limit = cycles + 4000000;
      while (!m.combine_done) {
        if (cycles > limit) {
          std::printf("%s: FAIL: the combine unit stopped at boundary %d\n", BENCH_NAME, i);
          return false;
        }
        m.behind_TVALID = sent_behind < behind.size() && coin(rng_) < valid;
        if (m.behind_TVALID)
          rtl::write_port(m.behind_TDATA, rtl::pack_rgba(behind[sent_behind], bits));
        m.front_TVALID = sent_front < front.size() && coin(rng_) < valid;
        if (m.front_TVALID) rtl::write_port(m.front_TDATA, rtl::pack_rgba(front[sent_front], bits));
        m.combined_TREADY = coin(rng_) < valid;
        m.eval();
        const bool took_behind = m.behind_TVALID && m.behind_TREADY;
        const bool took_front = m.front_TVALID && m.front_TREADY;
        const bool gave = m.combined_TVALID && m.combined_TREADY;
        if (gave) combined.push_back(rtl::unpack_rgba(rtl::read_port(m.combined_TDATA, 2), bits));
        h.tick();
        ++cycles;
        sent_behind += took_behind;
        sent_front += took_front;
      }
      m.behind_TVALID = m.front_TVALID = 0;
      if (combined.size() != front.size() || sent_behind != behind.size() ||
          sent_front != front.size()) {
        std::printf("%s: combine at boundary %d took %zu and %zu rays and gave %zu, not %zu\n",
                    BENCH_NAME, i, sent_behind, sent_front, combined.size(), front.size());
        ++mismatches;
        return true;
      }
      behind = std::move(combined);
    }
    const hw::RegionRegisters& r = regs.regions[0];
    const std::vector<hw::Rgba16> want = by_columns(baseplane.data(), r);
    for (std::size_t k = 0; k < want.size(); ++k) {
      const hw::Rgba16 &a = behind[k], &b = want[k];
      if (a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a) continue;
      if (mismatches++ < 5) {
        std::printf(
            "%s: combined ray %zu (column %zu, row %zu) differs from the golden baseplane\n",
            BENCH_NAME, k, k / static_cast<std::size_t>(r.y.count),
            k % static_cast<std::size_t>(r.y.count));
      }
    }
    compared += static_cast<long long>(want.size());
    return true;
  }

  bool fail() {
    ++result_.mismatches;
    return false;
  }
  bool timeout(const View& view) {
    std::printf("%s: FAIL: %s: the array stopped (no slice done in 4M clocks)\n", BENCH_NAME,
                view.name.c_str());
    return fail();
  }

  rtl::BenchOptions options_;
  std::mt19937_64 rng_;
  rtl::BenchResult result_;
};

}  // namespace

int main(int argc, char** argv) {
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, BENCH_NAME);
  std::printf("%s: %d PEs\n", BENCH_NAME, P);
  ArrayBench bench(options);
  std::vector<View> views;
  SceneRequest checker;
  checker.phantom = "checker:32";
  views.push_back(
      {"checker:32 paper view b2f, unshaded", checker, Order::kBackToFront, Shading::kNone});
  views.push_back({"checker:32 paper view b2f", checker, Order::kBackToFront});
  views.push_back({"checker:32 paper view f2b", checker, Order::kFrontToBack});
  // Beyond every other face (the paper's eye is beyond -z), alternating the order.
  const struct {
    const char* name;
    Vec3 eye, up;
    Order order;
  } faces[] = {{"checker:32 beyond -x f2b", {-20, 14, 12}, {0, -1, 0}, Order::kFrontToBack},
               {"checker:32 beyond +x b2f", {52, 18, 20}, {0, -1, 0}, Order::kBackToFront},
               {"checker:32 beyond -y f2b", {14, -20, 18}, {0, 0, 1}, Order::kFrontToBack},
               {"checker:32 beyond +y b2f", {18, 52, 14}, {0, 0, 1}, Order::kBackToFront},
               {"checker:32 beyond +z f2b", {14, 18, 52}, {0, -1, 0}, Order::kFrontToBack}};
  for (const auto& face : faces) {
    SceneRequest side = checker;
    side.eye = face.eye;
    side.up = face.up;
    side.look_at = Vec3{15.5, 15.5, 15.5};
    side.fov_deg = 60;
    views.push_back({face.name, side, face.order});
  }
  // An eye between voxels: the regions' ray shifts differ (a split takes the new region's).
  SceneRequest between = checker;
  between.eye = Vec3{15.7, 14.6, -9.3};
  between.look_at = Vec3{15.5, 15.5, 15.5};
  between.fov_deg = 90;
  views.push_back({"checker:32 eye between voxels f2b", between, Order::kFrontToBack});
  // Not a cube: every axis a different length.
  SceneRequest box;
  box.phantom = "checker:48";
  box.crop = std::array<int, 6>{0, 0, 0, 48, 40, 36};
  views.push_back({"checker 48x40x36 b2f", box, Order::kBackToFront});
  if (const auto mri = rtl::colin27_crop(BENCH_NAME)) {
    views.push_back({"Colin27 crop f2b", *mri, Order::kFrontToBack});
    views.push_back({"Colin27 crop b2f, unshaded", *mri, Order::kBackToFront, Shading::kNone});
  } else {
    ++bench.result().mismatches;
  }
  bool ok = true;
  for (const View& v : views) ok = bench.run_view(v, options.valid_probability) && ok;
  // One PE streams whole regions: it must keep to the overlapped schedule.
  if (P == 1) {
    for (int shaded = 0; shaded < 2; ++shaded) {
      long long cycles = 0, bound = 0;
      ok = bench.run_view(views[static_cast<std::size_t>(shaded)], 1.0, &cycles, &bound) && ok;
      std::printf("%s: %s without stalls: %lld clocks, bound %lld\n", BENCH_NAME,
                  views[static_cast<std::size_t>(shaded)].name.c_str(), cycles, bound);
      if (cycles > bound) {
        std::printf("%s: FAIL: the column banks do not overlap loading with sampling\n",
                    BENCH_NAME);
        ++bench.result().mismatches;
      }
    }
  }
  return rtl::verdict(BENCH_NAME, bench.result()) == 0 && ok ? 0 : 1;
}
