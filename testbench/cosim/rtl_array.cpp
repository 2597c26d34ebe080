#include "testbench/cosim/rtl_array.h"

#include <tlm_utils/simple_initiator_socket.h>
// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "host/registers.h"
#include "reference/error.h"
#include "testbench/array_layout.h"
#include "testbench/cosim/array_pins.h"
#include "testbench/cosim/rtl_kernels.h"
#include "tlm/control_block.h"
#include "tlm/design_point.h"
#include "tlm/dram.h"
#include "tlm/frame_job.h"
#include "tlm/frame_placement.h"
#include "tlm/host_driver.h"
#include "tlm/ray_words.h"
#include "tlm/register_map.h"
#include "tlm/slice_fetcher.h"
#include "tlm/strip_rows.h"
#include "tlm/volume_layout.h"

namespace erp::cosim {
namespace {

using tlm_model::Stamp;

using rtl::get_bits;
using rtl::put_bits;
using rtl::words_of;

constexpr int kWordBits = 5 * hw::kDefaultFormats.accum_bits;
// A frame that moves no slice beat and finishes no slice for this long has stopped.
constexpr long long kStallLimit = 4000000;

// The regions in processing order, and each one's slices.
int region_at(const hw::FrameRegisters& regs, int step) {
  return regs.front_to_back ? step : static_cast<int>(regs.regions.size()) - 1 - step;
}
int slice_count(const hw::RegionRegisters& r) {
  return r.slice_last >= r.slice_first ? r.slice_last - r.slice_first + 1 : 0;
}

// Which PE holds each window column on the region's n-th slice: its footprint's base voxel
// column (inside the volume clamped to nx - 2) mod P, as the ray issuer decides.
std::vector<int> owners_at(const hw::FrameRegisters& regs, int region, int slice, int pes) {
  const hw::RegionRegisters& r = regs.regions[static_cast<std::size_t>(region)];
  hw::AxisStepper sx(r.step_x);
  for (int n = 1; n <= slice; ++n) sx.next_slice(r.step_x);
  std::vector<hw::AxisPosition> positions(static_cast<std::size_t>(r.x.count));
  hw::step_axis(r.step_x, sx, regs.formats, positions.data());
  std::vector<int> owner(static_cast<std::size_t>(r.x.count));
  const int nx = regs.dims[0];
  for (int kx = 0; kx < r.x.count; ++kx) {
    owner[static_cast<std::size_t>(kx)] = rtl::column_owner(positions[static_cast<std::size_t>(kx)],
                                                            nx, pes, regs.formats.weight_bits);
  }
  return owner;
}

struct InjectedFault {
  bool tried = false, fired = false;
  // After which slice, in which PE (the link fault: the sender), which window ray (the bank
  // fault's).
  int slice = -1, pe = -1, ray = -1;
};

struct ArrayCounters {
  long long cycles = 0, clocked = 0, link_words = 0, far_migrations = 0;
  int strips = 0;
  bool done = false;
  std::vector<long long> slice_end_cycles;  // per slice, when every PE had composited it
};

// The adapter: the RTL array where the structural model has its PeArray.
class RtlArray : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<RtlArray> dram;

  SC_HAS_PROCESS(RtlArray);
  RtlArray(sc_core::sc_module_name name, const tlm_model::DesignPoint& design,
           const tlm_model::VolumeLayout& layout, tlm_model::ControlBlock& control,
           tlm_model::Dram& memory, std::uint64_t parts_start, double pin_rate, std::uint64_t seed)
      : sc_core::sc_module(name),
        design_(design),
        control_(control),
        parts_start_(parts_start),
        period_(design.period_ns(), sc_core::SC_NS),
        stream_("slice_stream", 1),
        fetcher_("fetcher", design, layout, stream_),
        pacer_(pin_rate, seed),
        pins_(make_array_pins(*find_array_model(design.pes), "pe_array")),
        memory_bits_(pins_->geometry().memory_bits()),
        address_bits_(pins_->geometry().address_bits()) {
    fetcher_.dram.bind(memory.socket);
    fetcher_.set_path(&ready_for_);
    SC_THREAD(run);
    set_stack_size(1 << 20);
  }
  const ArrayCounters& counters() const { return counters_; }
  const InjectedFault& fault() const { return fault_; }
  ArrayCosimOptions::Fault fault_kind_ = ArrayCosimOptions::Fault::kNone;  // set before the run
  void trace(sc_core::sc_trace_file* f) const { pins_->trace(f); }

 private:
  // One clock: inputs set, low half, the handshakes the edge registers, high half.
  // `at_low` runs with the clock low, where it sees the handshakes the edge will register.
  template <typename AtLow>
  void cycle(AtLow&& at_low) {
    pins_->clock(false);
    sc_core::wait(period_ / 2);
    at_low();
    pins_->clock(true);
    sc_core::wait(period_ / 2);
    ++counters_.clocked;
  }
  void cycle() {
    cycle([] {});
  }

  // The shader's tables, an entry a clock through its table port: once a frame.
  void write_tables(const hw::ShaderTables& tables) {
    for (const rtl::TableWrite& w : rtl::shader_table_writes(tables)) {
      pins_->table_write(true, w.reflectance, static_cast<int>(w.address), w.data);
      cycle();
    }
    pins_->table_write(false, false, 0, 0);
  }

  // A strip's registers: the scalars, then its regions a field a clock.
  void write_registers(const hw::FrameRegisters& regs) {
    ArrayScalars s;
    s.nx = static_cast<std::uint32_t>(regs.dims[0]);
    s.ny = static_cast<std::uint32_t>(regs.dims[1]);
    s.slices = static_cast<std::uint32_t>(regs.dims[2]);
    s.regions = static_cast<std::uint32_t>(regs.regions.size());
    s.descending = !regs.front_to_back;
    s.front_to_back = regs.front_to_back;
    s.termination_opacity = regs.termination_opacity;
    s.phong = regs.shader.phong;
    for (int i = 0; i < 3; ++i) {
      s.light[i] = static_cast<std::int32_t>(regs.shader.light[i]);
      s.anisotropy[i] = static_cast<std::int32_t>(regs.shader.anisotropy[i]);
    }
    s.fade_reciprocal = static_cast<std::uint64_t>(regs.shader.fade_reciprocal);
    pins_->scalars(s);
    pins_->slices_allowed(s.slices);
    const int regions = static_cast<int>(regs.regions.size());
    for (int step = 0; step < regions; ++step) {
      const hw::RegionRegisters& r = regs.regions[static_cast<std::size_t>(region_at(regs, step))];
      const auto fields = rtl::region_fields(r, slice_count(r));
      for (int field = 0; field < rtl::kRegionFields; ++field) {
        pins_->region_write(true, step, field,
                            static_cast<std::uint64_t>(fields[static_cast<std::size_t>(field)]));
        cycle();
      }
    }
    pins_->region_write(false, 0, 0, 0);
  }

  // The slice path: the slice on it, beat by beat, and when DRAM delivered each beat.
  struct SlicePath {
    const hw::FrameRegisters* regs = nullptr;
    long long base = 0;  // slices down the path before this frame
    std::deque<Words> beats;
    std::vector<sc_core::sc_time> due;
    std::size_t next = 0;
    int taken = 0;
    std::uint32_t window = 0;     // the slice's row window, as the array takes it
    bool window_pending = false;  // offered until the array takes it
    bool offering = false;
    bool awaiting_ready = false;  // the slice's first beat not yet timed to the path's ready
    Words offered;
  };

  // One clock with the slice path running: the next fetched slice taken when the last is
  // played, a beat offered once DRAM has it (and the pacer agrees) and held until taken. The
  // path has no slice buffer: the fetcher reads the next slice once the array has taken this
  // one's last beat, and its beats are timed as erp sim's distributor times them, a read issued
  // a first-word latency before the array can take the slice (its slice_TREADY, which no valid
  // drives): they arrive no earlier than that, at the pace DRAM delivered them. Without this the
  // adapter would hold a whole slice the path does not have.
  // Returns whether a beat moved.
  // A sectioned frame's slice is its strip's rows (SliceStream::row0, ny): its row window goes
  // to the array first, and a slice of no rows is played once its window is taken.
  bool step(SlicePath& path) {
    const int P = design_.pes, nx = path.regs->dims[0];
    if (path.next == path.due.size() && !path.window_pending && path.taken < path.regs->dims[2] &&
        !stream_.empty()) {
      tlm_utils::tlm_quantumkeeper qk;
      Stamp stamp;
      const tlm_model::SliceStream s = stream_.get(stamp, qk);
      const int ny = s.ny;
      ++path.taken;
      path.beats.clear();
      path.due.clear();
      path.next = 0;
      path.window = static_cast<std::uint32_t>(ny) << 16 | static_cast<std::uint32_t>(s.row0);
      path.window_pending = true;
      const double total = static_cast<double>((nx + P - 1) / P) * ny;
      for (int y = 0; y < ny; ++y) {
        for (int x0 = 0; x0 < nx; x0 += P) {
          Words beat(words_of(16 * P), 0);
          for (int p = 0; p < P && x0 + p < nx; ++p) {
            put_bits(beat, 16 * p, Words{s.voxels[static_cast<std::size_t>(y) * nx + x0 + p]}, 16);
          }
          path.beats.push_back(std::move(beat));
          const double k = static_cast<double>(path.due.size());
          path.due.push_back(stamp.first + (stamp.last - stamp.first) * (k / total));
        }
      }
      path.awaiting_ready = !path.due.empty();
    }
    if (path.awaiting_ready && pins_->slice_ready()) {
      path.awaiting_ready = false;
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      if (now > path.due.front()) {
        const sc_core::sc_time late = now - path.due.front();
        for (sc_core::sc_time& d : path.due) d += late;
      }
    }
    if (!path.offering && !path.awaiting_ready && path.next < path.due.size() &&
        path.due[path.next] <= sc_core::sc_time_stamp() && pacer_.go()) {
      path.offering = true;
      path.offered = path.beats[path.next];
    }
    pins_->slice(path.offering, path.offered);
    pins_->window(path.window_pending, path.window);
    bool moved = false, window_taken = false;
    cycle([&] {
      moved = path.offering && pins_->slice_ready();
      window_taken = path.window_pending && pins_->window_ready();
    });
    if (window_taken) {
      path.window_pending = false;
      if (path.due.empty()) ready_for_.publish(path.base + path.taken, sc_core::sc_time_stamp());
    }
    if (moved) {
      path.offering = false;
      ++path.next;
      if (path.next == path.due.size()) {
        ready_for_.publish(path.base + path.taken, sc_core::sc_time_stamp());
      }
    }
    return moved;
  }

  // The frame: slices from the fetcher onto the slice path until ap_done; with a bank fault,
  // the array held at the slice barrier after slice `fault_slice` while a bit flips.
  // `slices_before`: the slices of the frame's earlier strips (slice_end_cycles counts on).
  void stream_frame(const hw::FrameRegisters& regs, long long slice_base,
                    std::size_t slices_before) {
    const int slices = regs.dims[2];
    SlicePath path;
    path.regs = &regs;
    path.base = slice_base;
    using Fault = ArrayCosimOptions::Fault;
    const int fault_slice = fault_kind_ != Fault::kNone ? fault_slice_of(regs) : -1;
    // The slice barriers, in order: the bank fault's (after slice fault_slice), and front to
    // back each region's end but the last's, where its part leaves the banks before the resample
    // lane overwrites them two regions on.
    struct Barrier {
      long long slices;  // held until every PE has composited this many
      int part_step;     // the region part to read out, or -1: the bank fault
    };
    std::vector<Barrier> barriers;
    if (fault_kind_ == Fault::kBank && fault_slice >= 0) barriers.push_back({fault_slice + 1, -1});
    if (regs.front_to_back) {
      long long through = 0;
      for (int step = 0; step + 1 < static_cast<int>(regs.regions.size()); ++step) {
        through += slice_count(regs.regions[static_cast<std::size_t>(region_at(regs, step))]);
        barriers.push_back({through, step});
      }
    }
    std::sort(barriers.begin(), barriers.end(),
              [](const Barrier& a, const Barrier& b) { return a.slices < b.slices; });
    std::size_t next_barrier = 0;
    auto hold = [&] {
      pins_->slices_allowed(static_cast<std::uint32_t>(
          next_barrier < barriers.size() ? barriers[next_barrier].slices : slices));
    };
    hold();
    // The link fault is armed a few slices earlier, once slice `link_after` is composited: the
    // ray it hits has then a few slices to show through, not only the front face's.
    const int link_after = fault_slice - 3;
    if (fault_kind_ == Fault::kLink) fault_.slice = link_after;
    long long quiet = 0, last_done = 0;
    pins_->start(true);
    cycle();
    pins_->start(false);
    while (true) {
      const bool moved = step(path);
      if (pins_->done()) break;
      const long long done = pins_->least_slices_done();
      while (static_cast<long long>(counters_.slice_end_cycles.size() - slices_before) < done) {
        counters_.slice_end_cycles.push_back(
            static_cast<long long>((sc_core::sc_time_stamp() - frame_start_) / period_ + 0.5));
      }
      while (next_barrier < barriers.size() && done >= barriers[next_barrier].slices) {
        const int step_index = barriers[next_barrier].part_step;
        if (step_index < 0) {
          flip_bank_bit(regs, fault_slice, path);
        } else {
          const sc_core::sc_time from = sc_core::sc_time_stamp();
          std::vector<unsigned char> part = read_window(regs, step_index, &path);
          parts_written_ = std::max(
              parts_written_,
              write_window(part_bases_[static_cast<std::size_t>(region_at(regs, step_index))], part,
                           from));
        }
        ++next_barrier;
        hold();
      }
      // The forced link word: armed from the migration after slice `link_after` on.
      if (fault_kind_ == Fault::kLink && link_after >= 0 && done > link_after) {
        pins_->link_fault(!pins_->link_fault_fired());
        if (pins_->link_fault_fired()) fault_.fired = fault_.tried = true, fault_.pe = 0;
      }
      quiet = moved || done != last_done ? 0 : quiet + 1;
      last_done = done;
      if (quiet > kStallLimit) {
        throw std::runtime_error(
            "RTL pe_array stopped after " + std::to_string(done) + " of " + std::to_string(slices) +
            " slices" +
            (strips_ > 1 ? " of strip " + std::to_string(strip_) + " of " + std::to_string(strips_)
                         : std::string()));
      }
    }
    pins_->slice(false, path.offered);
    pins_->window(false, path.window);
  }

  // A fault's slice: near the eye (a few before the last), inside a region, so that a ray the
  // bank fault hits stays in its PE into the next slice, and rays migrate after it.
  static int fault_slice_of(const hw::FrameRegisters& regs) {
    std::vector<int> region_of;
    for (int step = 0; step < static_cast<int>(regs.regions.size()); ++step) {
      const int region = region_at(regs, step);
      for (int n = 0; n < slice_count(regs.regions[static_cast<std::size_t>(region)]); ++n) {
        region_of.push_back(step);
      }
    }
    for (int k = static_cast<int>(region_of.size()) - 3; k >= 0; --k) {
      if (region_of[static_cast<std::size_t>(k)] == region_of[static_cast<std::size_t>(k + 1)]) {
        return k;
      }
    }
    return -1;
  }

  // With every PE held after slice k: of the rays that are not empty and whose column keeps its
  // PE into slice k + 1, the least opaque (the likeliest to show through what lies in front)
  // gets one bit of its red flipped in that PE's bank, through the host port: each candidate
  // read a clock, then one write.
  void flip_bank_bit(const hw::FrameRegisters& regs, int k, SlicePath& path) {
    const int P = design_.pes, bits = regs.formats.accum_bits;
    int step_index = 0, n = k;
    while (n >= slice_count(regs.regions[static_cast<std::size_t>(region_at(regs, step_index))])) {
      n -= slice_count(regs.regions[static_cast<std::size_t>(region_at(regs, step_index))]);
      ++step_index;
    }
    const int region = region_at(regs, step_index), half = step_index & 1;
    const hw::RegionRegisters& r = regs.regions[static_cast<std::size_t>(region)];
    const std::vector<int> now = owners_at(regs, region, n, P);
    const std::vector<int> next = owners_at(regs, region, n + 1, P);
    const Words none(words_of(address_bits_ * P), 0);
    auto address_of = [&](int p, int kx, int ky) {
      Words address = none;
      put_bits(address, address_bits_ * p,
               rtl::buffer_address(memory_bits_, half, kx, ky, r.x.count), address_bits_);
      return address;
    };
    int best_kx = -1, best_ky = -1;
    std::uint32_t best_alpha = 0;
    Words best;
    for (int kx = 0; kx < r.x.count; ++kx) {
      const int p = now[static_cast<std::size_t>(kx)];
      if (p != next[static_cast<std::size_t>(kx)]) continue;
      for (int ky = 0; ky < r.y.count; ++ky) {
        pins_->buffer(true, address_of(p, kx, ky));
        for (int clock = 0; clock < rtl::kBufferReadClocks; ++clock) step(path);
        const Words word = get_bits(pins_->buffer_data(), kWordBits * p, kWordBits);
        const std::uint32_t alpha = rtl::unpack_rgba(word, bits).a;
        if (alpha != 0 && (best_kx < 0 || alpha < best_alpha)) {
          best_kx = kx, best_ky = ky, best_alpha = alpha, best = word;
        }
      }
    }
    if (best_kx >= 0) {
      const int p = now[static_cast<std::size_t>(best_kx)];
      best[static_cast<std::size_t>((bits - 2) / 32)] ^= 1u << ((bits - 2) % 32);  // red
      Words data(words_of(kWordBits * P), 0);
      put_bits(data, kWordBits * p, best, kWordBits);
      pins_->buffer(true, address_of(p, best_kx, best_ky));
      pins_->buffer_write(1u << p, data);
      step(path);
      pins_->buffer_write(0, data);
      fault_ = {true, true, k, p, best_ky * r.x.count + best_kx};
    }
    fault_.tried = true;
    pins_->buffer(false, none);
  }

  // A window out of the banks (processing step `step_index`'s, in its half), each column from the
  // PE that held it on the region's last slice, all PEs a ray a clock, column by column as in DRAM.
  // `path`: the slice path, kept running while the array is held at a barrier.
  // `rows`: only those rows of it (a strip's own rows of the baseplane), as they lie in DRAM.
  std::vector<unsigned char> read_window(const hw::FrameRegisters& regs, int step_index,
                                         SlicePath* path, host::RowSpan rows = {0, -2}) {
    const int P = design_.pes, half = step_index & 1;
    const int region = region_at(regs, step_index);
    const hw::RegionRegisters& r = regs.regions[static_cast<std::size_t>(region)];
    if (rows.last == -2) rows = {0, r.y.count - 1};
    const std::vector<int> owner = owners_at(regs, region, slice_count(r) - 1, P);
    std::vector<std::vector<std::pair<int, int>>> rays(static_cast<std::size_t>(P));
    for (int kx = 0; kx < r.x.count; ++kx) {
      for (int ky = rows.first; ky <= rows.last; ++ky) {
        rays[static_cast<std::size_t>(owner[static_cast<std::size_t>(kx)])].push_back({kx, ky});
      }
    }
    std::size_t longest = 0;
    for (const auto& list : rays) longest = std::max(longest, list.size());
    const int bytes = design_.ray_bytes(), bits = regs.formats.accum_bits;
    std::vector<unsigned char> data(static_cast<std::size_t>(r.x.count) * rows.count() * bytes);
    const std::size_t latency = rtl::kBufferReadClocks;
    for (std::size_t i = 0; i < longest + latency; ++i) {
      if (i >= latency) {  // the words addressed `latency` clocks before
        const std::size_t n = i - latency;
        const Words all = pins_->buffer_data();
        for (int p = 0; p < P; ++p) {
          const auto& list = rays[static_cast<std::size_t>(p)];
          if (n >= list.size()) continue;
          const hw::Rgba16 ray = rtl::unpack_rgba(get_bits(all, kWordBits * p, kWordBits), bits);
          const auto [kx, ky] = list[n];
          tlm_model::pack_ray(
              ray, bits,
              &data[(static_cast<std::size_t>(kx) * rows.count() + ky - rows.first) * bytes],
              bytes);
        }
      }
      if (i + 1 == longest + latency) break;
      Words address(words_of(address_bits_ * P), 0);
      for (int p = 0; p < P; ++p) {
        const auto& list = rays[static_cast<std::size_t>(p)];
        if (i >= list.size()) continue;
        put_bits(address, address_bits_ * p,
                 rtl::buffer_address(memory_bits_, half, list[i].first, list[i].second, r.x.count),
                 address_bits_);
      }
      pins_->buffer(true, address);
      if (path) {
        step(*path);
      } else {
        cycle();
      }
    }
    pins_->buffer(false, Words(words_of(address_bits_ * P), 0));
    return data;
  }

  // Into DRAM at `address`: the columns stream there as they are read, from `read_from` (when
  // the first was read) on; returns when the write is done, no earlier than the last read.
  sc_core::sc_time write_window(std::uint64_t address, std::vector<unsigned char>& data,
                                sc_core::sc_time read_from) {
    const sc_core::sc_time reads_done = sc_core::sc_time_stamp();
    const sc_core::sc_time written = tlm_model::gathered_transport(
        dram, tlm::TLM_WRITE_COMMAND, {{address, static_cast<std::uint32_t>(data.size())}},
        data.data(), data.size(), sc_core::SC_ZERO_TIME, "erp/rtl_array");
    return std::max(reads_done, read_from + (written - reads_done));
  }

  // Front to back, the frame's end: from the back, each region's part in DRAM under the merge
  // of the part behind it, through the combine unit, both parts read from DRAM before it starts
  // and the combined part written back over the front one. Returns when part 0, the baseplane,
  // is in DRAM.
  // The last combine leaves the strip's own rows of the baseplane.
  sc_core::sc_time combine_parts(const tlm_model::SectionImage& strip,
                                 sc_core::sc_time all_written) {
    const hw::FrameRegisters& regs = strip.regs;
    const int bytes = design_.ray_bytes(), bits = regs.formats.accum_bits;
    sc_core::sc_time ready = all_written;
    for (int i = static_cast<int>(regs.regions.size()) - 1; i >= 1; --i) {
      const hw::RegionRegisters &back = regs.regions[static_cast<std::size_t>(i)],
                                &front = regs.regions[static_cast<std::size_t>(i - 1)];
      const std::size_t behind_bytes =
          static_cast<std::size_t>(back.x.count) * back.y.count * bytes;
      const std::size_t front_bytes =
          static_cast<std::size_t>(front.x.count) * front.y.count * bytes;
      wait_clocks_until(ready);
      std::vector<unsigned char> in(behind_bytes + front_bytes);
      const sc_core::sc_time read = tlm_model::gathered_transport(
          dram, tlm::TLM_READ_COMMAND,
          {{part_bases_[static_cast<std::size_t>(i)], static_cast<std::uint32_t>(behind_bytes)},
           {part_bases_[static_cast<std::size_t>(i - 1)], static_cast<std::uint32_t>(front_bytes)}},
          in.data(), in.size(), sc_core::SC_ZERO_TIME, "erp/rtl_array");
      wait_clocks_until(read);
      const std::size_t behind_rays = behind_bytes / bytes, front_rays = front_bytes / bytes;
      auto ray_at = [&](std::size_t k) {
        return rtl::pack_rgba(tlm_model::unpack_ray(&in[k * bytes], bits), bits);
      };
      std::vector<unsigned char> out(front_bytes);
      std::size_t sent_behind = 0, sent_front = 0, received = 0;
      long long quiet = 0;
      bool offering_behind = false, offering_front = false;  // held until taken
      pins_->combine_start(true, i);
      cycle();
      pins_->combine_start(false, i);
      while (!pins_->combine_done()) {
        // --pin-rate paces the unit's streams as it does the slice path.
        offering_behind = offering_behind || (sent_behind < behind_rays && pacer_.go());
        offering_front = offering_front || (sent_front < front_rays && pacer_.go());
        const bool ready = pacer_.go();
        pins_->combine_in(offering_behind, offering_behind ? ray_at(sent_behind) : Words{},
                          offering_front,
                          offering_front ? ray_at(behind_rays + sent_front) : Words{});
        pins_->combined_ready(ready);
        bool took_behind = false, took_front = false, gave = false;
        Words combined;
        cycle([&] {
          took_behind = offering_behind && pins_->behind_ready();
          took_front = offering_front && pins_->front_ready();
          gave = ready && pins_->combined_valid();
          combined = pins_->combined();
        });
        sent_behind += took_behind;
        sent_front += took_front;
        offering_behind = offering_behind && !took_behind;
        offering_front = offering_front && !took_front;
        if (gave && received < front_rays) {
          tlm_model::pack_ray(rtl::unpack_rgba(combined, bits), bits, &out[received * bytes],
                              bytes);
        }
        received += gave;
        quiet = took_behind || took_front || gave ? 0 : quiet + 1;
        if (quiet > kStallLimit) {
          throw std::runtime_error("RTL combine unit stopped at region boundary " +
                                   std::to_string(i));
        }
      }
      pins_->combine_in(false, Words{}, false, Words{});
      if (received != front_rays || sent_behind != behind_rays || sent_front != front_rays) {
        throw std::runtime_error("RTL combine unit at region boundary " + std::to_string(i) +
                                 " returned " + std::to_string(received) + " of " +
                                 std::to_string(front_rays) + " rays");
      }
      if (i > 1) {
        ready = tlm_model::gathered_transport(dram, tlm::TLM_WRITE_COMMAND,
                                              {{part_bases_[static_cast<std::size_t>(i - 1)],
                                                static_cast<std::uint32_t>(front_bytes)}},
                                              out.data(), out.size(), sc_core::SC_ZERO_TIME,
                                              "erp/rtl_array");
        continue;
      }
      // Part 0: the strip's rows of each column (the combined part lies column by column).
      std::vector<unsigned char> rows;
      for (int kx = 0; kx < front.x.count; ++kx) {
        const std::size_t column = static_cast<std::size_t>(kx) * front.y.count + strip.rows_from;
        rows.insert(rows.end(), out.begin() + static_cast<long>(column * bytes),
                    out.begin() + static_cast<long>((column + strip.rows) * bytes));
      }
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      ready = write_baseplane(strip, front.x.count, rows, now);
    }
    return ready;
  }

  // Waits whole clocks until `t`, the array's clock not toggled meanwhile.
  void wait_clocks_until(sc_core::sc_time t) {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (t <= now) return;
    sc_core::wait(period_ * std::ceil((t - now) / period_));
  }

  // The strip's own rows of the baseplane, column by column as they were read, into their
  // places in DRAM (unsectioned, the whole window: one run); returns as write_window does.
  sc_core::sc_time write_baseplane(const tlm_model::SectionImage& strip, int columns,
                                   std::vector<unsigned char>& data, sc_core::sc_time read_from) {
    const int bytes = design_.ray_bytes();
    const tlm_model::FrameJob::BaseplaneOut out{strip.baseplane, strip.rows_from, strip.rows_to,
                                                strip.rows, strip.window_rows};
    std::vector<tlm_model::Gather::Run> runs;
    for (int kx = 0; kx < columns; ++kx) {
      const std::uint64_t at = out.address(kx, bytes);
      const auto length = static_cast<std::uint32_t>(strip.rows * bytes);
      if (!runs.empty() && runs.back().address + runs.back().bytes == at) {
        runs.back().bytes += length;
      } else {
        runs.push_back({at, length});
      }
    }
    const sc_core::sc_time reads_done = sc_core::sc_time_stamp();
    const sc_core::sc_time written =
        tlm_model::gathered_transport(dram, tlm::TLM_WRITE_COMMAND, std::move(runs), data.data(),
                                      data.size(), sc_core::SC_ZERO_TIME, "erp/rtl_array");
    return std::max(reads_done, read_from + (written - reads_done));
  }

  // One strip (unsectioned, the frame) through the array: its registers, ap_start, its slices,
  // and its rows of the baseplane into DRAM. Returns when they are there.
  sc_core::sc_time run_strip(const tlm_model::SectionImage& strip, bool sectioned,
                             long long slice_base) {
    const hw::FrameRegisters& regs = strip.regs;
    part_bases_ =
        tlm_model::part_bases(regs, parts_start_, design_.ray_bytes(), design_.dram.burst_bytes);
    parts_written_ = sc_core::sc_time_stamp();
    write_registers(regs);
    fetcher_.begin_frame(&regs, sc_core::sc_time_stamp(), slice_base,
                         sectioned ? tlm_model::strip_rows(regs) : std::vector<host::RowSpan>{});
    ready_for_.publish(slice_base, sc_core::sc_time_stamp());
    const std::size_t slices_before = counters_.slice_end_cycles.size();
    stream_frame(regs, slice_base, slices_before);
    // The last window out of the banks: back to front the baseplane; front to back the last
    // region's part, then the combine from the back once every part is in DRAM.
    const int last_step = static_cast<int>(regs.regions.size()) - 1;
    const int last_region = region_at(regs, last_step);
    const sc_core::sc_time strip_end = sc_core::sc_time_stamp();
    sc_core::sc_time end;
    if (last_region == 0) {
      std::vector<unsigned char> rows = read_window(
          regs, last_step, nullptr, {strip.rows_from, strip.rows_from + strip.rows - 1});
      end = write_baseplane(strip, regs.regions[0].x.count, rows, strip_end);
    } else {
      std::vector<unsigned char> window = read_window(regs, last_step, nullptr);
      end = write_window(part_bases_[static_cast<std::size_t>(last_region)], window, strip_end);
      end = combine_parts(strip, std::max(parts_written_, end));
    }
    const Words far = pins_->far_migrations();  // the issuer counts a strip's
    for (int p = 0; p < design_.pes; ++p)
      counters_.far_migrations += far[static_cast<std::size_t>(p)];
    return end;
  }

  void run() {
    for (int i = 0; i < 4; ++i) {
      pins_->reset_n(false);
      cycle();
    }
    pins_->reset_n(true);
    long long slice_base = 0;
    while (true) {
      sc_core::wait(control_.start);
      const int sections = control_.sections();
      // On the heap: a SystemC thread's stack is small.
      std::vector<std::unique_ptr<tlm_model::SectionImage>> strips;
      for (int s = 0; s < sections; ++s) {
        strips.push_back(std::make_unique<tlm_model::SectionImage>(
            tlm_model::decode_section(control_.section_words(s))));
      }
      const auto tables = std::make_unique<hw::ShaderTables>();
      tlm_model::decode_tables(control_.table_words(), strips.front()->regs.formats, *tables);
      frame_start_ = sc_core::sc_time_stamp();  // the table load is part of the frame
      parts_written_ = frame_start_;
      write_tables(*tables);
      // The strips one after another, each once the last one's rows are in DRAM; a fault in the
      // middle one, as erp sim puts it.
      const ArrayCosimOptions::Fault fault = fault_kind_;
      sc_core::sc_time end = sc_core::sc_time_stamp();
      strips_ = sections;
      for (int s = 0; s < sections; ++s) {
        strip_ = s;
        fault_kind_ = s == sections / 2 ? fault : ArrayCosimOptions::Fault::kNone;
        end = run_strip(*strips[static_cast<std::size_t>(s)], sections > 1, slice_base);
        const sc_core::sc_time now = sc_core::sc_time_stamp();
        if (end > now) sc_core::wait(end - now);
        slice_base += strips[static_cast<std::size_t>(s)]->regs.dims[2];
      }
      fault_kind_ = fault;
      counters_.cycles = static_cast<long long>((end - frame_start_) / period_ + 0.5);
      const Words links = pins_->link_words();  // the link ports count the whole frame
      for (int p = 0; p < design_.pes; ++p) {
        counters_.link_words += static_cast<long long>(links[2 * static_cast<std::size_t>(p)]) |
                                static_cast<long long>(links[2 * static_cast<std::size_t>(p) + 1])
                                    << 32;
      }
      counters_.strips = sections;
      counters_.done = true;
      control_.set_done();
    }
  }

  const tlm_model::DesignPoint& design_;
  tlm_model::ControlBlock& control_;
  std::uint64_t parts_start_;              // DRAM: where each strip's parts start
  std::vector<std::uint64_t> part_bases_;  // the strip's: each region's part
  sc_core::sc_time period_, frame_start_, parts_written_;
  tlm_model::TimedFifo<tlm_model::SliceStream> stream_;
  tlm_model::SliceFetcher fetcher_;
  tlm_model::TimedSignal ready_for_;
  Pacer pacer_;
  std::unique_ptr<ArrayPins> pins_;
  int memory_bits_, address_bits_;  // of the model's bank addresses
  ArrayCounters counters_;
  int strip_ = 0, strips_ = 1;  // the strip running, of how many
  InjectedFault fault_;
};

std::uint64_t aligned(std::uint64_t bytes, std::uint64_t to) { return (bytes + to - 1) / to * to; }

// What the verilated array cannot take, named before anything runs.
// `strips`: the frame's (one, unsectioned): each one's slices and windows must fit the banks.
void check_frame(const hw::FrameRegisters& regs, const std::vector<host::Section>& strips,
                 const tlm_model::DesignPoint& d, const hw::PipelineParams& params) {
  const ArrayModel* model = find_array_model(d.pes);
  if (!model) {
    throw InputError("--rtl array is verilated for " + array_model_pes() + " PEs; --pes " +
                     std::to_string(d.pes) + " is not one of them");
  }
  if (params.slice_path_voxels_per_clock != 0 && d.slice_path != d.pes) {
    throw InputError("--rtl array: the RTL slice path takes P voxels a clock; --slice-path " +
                     std::to_string(d.slice_path) + " is not P = " + std::to_string(d.pes));
  }
  check_rtl_formats(regs.formats);
  if (static_cast<int>(regs.regions.size()) > kArrayMaxRegions) {
    throw InputError("--rtl array holds " + std::to_string(kArrayMaxRegions) +
                     " regions' registers; this view has " + std::to_string(regs.regions.size()));
  }
  const int columns = (regs.dims[0] + d.pes - 1) / d.pes;
  const std::string strip_of =
      strips.size() > 1 ? " in " + std::to_string(strips.size()) + " strips" : "";
  for (const host::Section& strip : strips) {
    int rows = regs.dims[1];
    if (strips.size() > 1) {
      rows = 0;
      for (const host::RowSpan& span : tlm_model::strip_rows(strip.regs)) {
        rows = std::max(rows, span.count());
      }
    }
    if (columns > model->max_columns || rows > model->max_rows) {
      throw InputError("--rtl array: at P = " + std::to_string(d.pes) +
                       " each PE's column banks hold " + std::to_string(model->max_columns) +
                       " columns of " + std::to_string(model->max_rows) +
                       " voxels; this view's slices" + strip_of + " need " +
                       std::to_string(columns) + " of " + std::to_string(rows));
    }
    for (const hw::RegionRegisters& r : strip.regs.regions) {
      const long long rays = static_cast<long long>(r.x.count) * r.y.count;
      if (rays > model->max_rays || r.x.count > model->max_window ||
          r.y.count > model->max_window) {
        throw InputError(
            "--rtl array: at P = " + std::to_string(d.pes) +
            " the compositing buffer holds windows of " + std::to_string(model->max_rays) +
            " rays, at most " + std::to_string(model->max_window) + " along an axis; this view" +
            strip_of + " needs " + std::to_string(r.x.count) + "x" + std::to_string(r.y.count));
      }
    }
  }
}

}  // namespace

ArrayCosimResult run_array_cosim(const Scene& scene, const RenderOptions& options,
                                 const hw::Formats& formats, const ArrayCosimOptions& opts,
                                 ThreadPool& pool) {
  const auto wall_start = std::chrono::steady_clock::now();
  tlm_model::DesignPoint design =
      tlm_model::make_design_point(opts.params, formats, scene.volume.dims);
  tlm_model::resolve_sections(design);
  const TransferFunction tf = TransferFunction::from_spec(scene.tf);
  const auto tables = host::make_tables(tf, options.phong, formats);
  const Camera camera = make_camera(scene.view);
  FrameSetup setup{camera, tf,
                   make_plan(scene.volume.dims, scene.volume.spacing, camera, options.method),
                   RenderVolume{}, 0.0};
  const hw::FrameRegisters regs = host::make_registers(setup.plan, setup.camera, options, formats);

  tlm_model::VolumeLayout layout(scene.volume.dims, design.layout, design.brick,
                                 design.dram_voxel_bytes());
  const std::uint64_t parts_start =
      aligned(layout.bytes(), static_cast<std::uint64_t>(design.dram.burst_bytes));
  tlm_model::FramePlacement placed =
      tlm_model::place_frame(regs, design, parts_start, tlm_model::encode_tables(*tables, formats));
  check_frame(regs, placed.sections, design, opts.params);
  const hw::VoxelMemory volume = host::quantise_index_volume(scene.volume, scene.window, formats);

  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_core::sc_time(100, sc_core::SC_US));
  tlm_model::Dram dram("dram", placed.end, design.dram);
  tlm_model::ControlBlock control("control");
  RtlArray array("array", design, layout, control, dram, parts_start, opts.pin_rate, opts.seed);
  array.dram.bind(dram.socket);
  array.fault_kind_ = opts.fault;
  std::vector<tlm_model::HostFrame> frames;
  frames.push_back(std::move(placed.host));
  tlm_model::HostDriver host_driver("host", volume, layout, std::move(frames), formats.accum_bits,
                                    design.ray_bytes(), control);
  host_driver.dram.bind(dram.socket);
  host_driver.control.bind(control.socket);
  sc_core::sc_trace_file* trace = nullptr;
  if (!opts.trace_path.empty()) {
    std::string base = opts.trace_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0)
      base.resize(base.size() - 4);
    trace = sc_core::sc_create_vcd_trace_file(base.c_str());
    array.trace(trace);
  }
  const auto simulation_start = std::chrono::steady_clock::now();
  sc_core::sc_start();
  const double simulation_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - simulation_start).count();
  if (trace) sc_core::sc_close_vcd_trace_file(trace);
  const ArrayCounters& c = array.counters();
  if (!c.done || host_driver.baseplanes().size() != 1) {
    throw std::runtime_error("co-simulation ended before the frame was done");
  }

  ArrayCosimResult result;
  result.frame.baseplane_words.assign(host_driver.baseplanes()[0].begin(),
                                      host_driver.baseplanes()[0].end());
  finish_golden_frame(result.frame, setup, formats, pool);
  result.cycles = c.cycles;
  result.rtl_cycles = c.clocked;
  result.rtl_seconds = simulation_seconds;
  const double seconds = static_cast<double>(c.cycles) * design.period_ns() * 1e-9;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json& rep = result.report;
  rep["design"] = {{"pes", design.pes},
                   {"clock_mhz", 1e3 / design.period_ns()},
                   {"volume", {scene.volume.dims[0], scene.volume.dims[1], scene.volume.dims[2]}},
                   {"slice_path_voxels_per_clock", design.slice_path},
                   {"sections", c.strips},
                   {"dram", {{"layout", tlm_model::layout_name(design.layout)}}}};
  rep["frame"] = {{"cycles", c.cycles},
                  {"seconds", seconds},
                  {"fps", 1 / seconds},
                  {"slice_end_cycles", c.slice_end_cycles}};
  rep["links"] = {{"words_per_frame", c.link_words},
                  {"columns_past_a_neighbour", c.far_migrations}};
  rep["rtl"] = {{"model", "pe_array"},
                {"pes", design.pes},
                {"pin_rate", opts.pin_rate},
                {"cycles_clocked", c.clocked},
                {"wall_seconds", simulation_seconds},
                {"cycles_per_second", c.clocked / std::max(simulation_seconds, 1e-9)}};
  rep["content_hash"] = host::content_hash_json(result.frame);
  if (opts.fault != ArrayCosimOptions::Fault::kNone) {
    const InjectedFault& f = array.fault();
    rep["fault"] = {{"kind", opts.fault == ArrayCosimOptions::Fault::kBank ? "bank" : "link"},
                    {"fired", f.fired},
                    {"after_slice", f.slice},
                    {"pe", f.pe},
                    {"ray", f.ray}};
  }
  rep["wall_seconds"] = wall;
  return result;
}

}  // namespace erp::cosim
