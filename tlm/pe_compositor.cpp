// The PE's compositor: its compositing-buffer banks, the ray columns that move between PEs,
// its resampler lane between regions, and the frame's end (the baseplane or the region parts to
// DRAM).
#include <algorithm>
#include <set>

#include "tlm/pe.h"
#include "tlm/ray_words.h"

namespace erp::tlm_model {
namespace {

// The window-local centre of new column j of a merge from `src` into `dst`.
int merge_centre(const hw::RegionRegisters& src, const hw::RegionRegisters& dst, int j) {
  return 2 * (dst.x.first + j) - src.shift_x - src.x.first;
}

}  // namespace

void Pe::begin_window(const SlicePlan& plan) {
  const hw::FrameRegisters& regs = *job_->regs;
  const hw::RegionRegisters& r = regs.regions[plan.region];
  bank_ = 0;
  banks_[0].reset(r.x.count, r.y.count, regs.front_to_back);
  banks_[1].reset(0, 0, regs.front_to_back);
  for (int kx = 0; kx < r.x.count; ++kx) {
    if (plan.owner[static_cast<std::size_t>(kx)] == id_) banks_[0].create(kx);
  }
}

void Pe::send_rows(std::map<int, Message> out, Stamp sent, sc_time listed) {
  // A sender per direction sends its columns row by row as the rows are written back: the last
  // row's words leave after the slice's end, one a clock. Nothing leaves before the list is
  // made; the rows written back by then leave from that clock, a word a clock.
  long long per_row[2] = {0, 0}, words[2] = {0, 0};
  for (const auto& [to, m] : out) {
    const int way = ring_.steps_between(id_, to) > 0;
    per_row[way] += static_cast<long long>(m.columns.size());
    for (const RayColumn& c : m.columns) words[way] += static_cast<long long>(c.rays.size());
  }
  for (auto& [to, m] : out) {
    const int steps = ring_.steps_between(id_, to);
    const int way = steps > 0;
    ring_.send(id_, steps, std::move(m),
               {std::max(sent.first, listed),
                std::max(sent.last + cycles(per_row[way]), listed + cycles(words[way]))});
  }
}

Stamp Pe::migrate(const SlicePlan& before, const SlicePlan& after, Stamp sent, sc_time listed,
                  tlm_utils::tlm_quantumkeeper& qk) {
  const FrameJob& job = *job_;
  RayBank& bank = banks_[bank_];
  const int columns = bank.columns();
  const bool faults = job.fault.kind != FaultPlan::Kind::kNone;
  std::map<int, Message> out;
  std::set<int> from;
  for (int kx = 0; kx < columns; ++kx) {
    const int was = before.owner[static_cast<std::size_t>(kx)];
    const int will = after.owner[static_cast<std::size_t>(kx)];
    if (was != id_ && will == id_) from.insert(was);
    if (was == id_ && will != id_) {
      Message& m = out[will];
      m.kind = MessageKind::kMigration;
      m.slice = after.index;
      std::unique_ptr<RayColumn> c = bank.take(kx);
      if (!c) {
        if (!faults) SC_REPORT_FATAL("erp/pe", "migration: a column this PE owns is not here");
        ++counters_.missing_columns;
        continue;
      }
      int to = will;
      if (job.fault.kind == FaultPlan::Kind::kOwner && id_ == 0 && !counters_.owner_fault_fired &&
          after.index >= job.fault.slice && c->carries_opacity()) {
        // The wrong neighbour: the adjacent PE on the other side. The column carries a ray with
        // opacity, so losing it reaches the image (an opacity-free one, a front-to-back column
        // holding only the opacity in front, say, can vanish unseen behind transparent voxels).
        const int away = ring_.steps_between(id_, will) > 0 ? -1 : 1;
        to = (id_ + away + design_.pes) % design_.pes;
        counters_.owner_fault_fired = true;
      }
      if (to == will) {
        m.columns.push_back(std::move(*c));
      } else {
        Message& wrong = out[to];
        wrong.kind = MessageKind::kMigration;
        wrong.slice = after.index;
        wrong.columns.push_back(std::move(*c));
      }
    }
  }
  send_rows(std::move(out), sent, listed);
  Stamp in{clock_of(qk), clock_of(qk)};
  for (int q : from) {
    Stamp s;
    Message m = mailbox.take(message_key(after.index, MessageKind::kMigration), q, s, qk);
    in.first = std::max(in.first, s.first);
    in.last = std::max(in.last, s.last);
    for (RayColumn& c : m.columns) {
      if (after.owner[static_cast<std::size_t>(c.column)] != id_) {
        ++counters_.stray_columns;  // misrouted: not this PE's to keep
        continue;
      }
      bank.put(std::make_unique<RayColumn>(std::move(c)));
    }
  }
  for (int kx = 0; kx < columns; ++kx) {
    if (after.owner[static_cast<std::size_t>(kx)] == id_ && !bank.find(kx)) {
      if (!faults) SC_REPORT_FATAL("erp/pe", "migration: a column did not arrive");
      ++counters_.missing_columns;
      bank.create(kx);
    }
  }
  return in;
}

sc_time Pe::resample(const SlicePlan& before, const SlicePlan& after, Stamp sent, sc_time listed,
                     tlm_utils::tlm_quantumkeeper& qk) {
  const FrameJob& job = *job_;
  const hw::FrameRegisters& regs = *job.regs;
  const hw::Formats& f = regs.formats;
  const bool f2b = regs.front_to_back;
  const hw::RegionRegisters& src = regs.regions[before.region];
  const hw::RegionRegisters& dst = regs.regions[after.region];
  RayBank& old_bank = banks_[bank_];
  RayBank& new_bank = banks_[1 - bank_];
  new_bank.reset(dst.x.count, dst.y.count, f2b);
  // The source columns each new column reads: a merge's 3 around its centre, a split's 2
  // parents (the same twice when the child continues one).
  auto taps = [&](int j, int out[3]) {
    if (!f2b) {
      const int c = merge_centre(src, dst, j);
      out[0] = c - 1, out[1] = c, out[2] = c + 1;
      return 3;
    }
    int p[2];
    hw::split_parents(dst.x.first + j, dst.shift_x, p);
    out[0] = p[0] - src.x.first, out[1] = p[1] - src.x.first;
    return 2;
  };
  const MessageKind kind = f2b ? MessageKind::kSplitTaps : MessageKind::kMergeTaps;
  std::map<int, std::set<int>> send;  // destination -> source columns
  std::set<int> from, read;
  for (int j = 0; j < dst.x.count; ++j) {
    const int o = after.owner[static_cast<std::size_t>(j)];
    int t[3];
    const int n = taps(j, t);
    for (int i = 0; i < n; ++i) {
      if (t[i] < 0 || t[i] >= src.x.count) continue;
      const int holder = before.owner[static_cast<std::size_t>(t[i])];
      if (holder == id_ && o != id_) send[o].insert(t[i]);
      if (o == id_ && holder != id_) from.insert(holder);
      if (o == id_) read.insert(t[i]);
    }
  }
  const sc_time now = clock_of(qk);
  std::map<int, Message> out;
  for (auto& [to, columns] : send) {
    Message& m = out[to];
    m.kind = kind;
    m.slice = after.index;
    for (int c : columns) {
      const RayColumn* col = old_bank.find(c);
      if (!col) continue;  // lost to an injected fault
      // A merge reads the rays, a split only the opacity in front.
      m.columns.push_back(*col);
      if (f2b) {
        m.columns.back().rays.clear();
      } else {
        m.columns.back().front.clear();
      }
    }
  }
  send_rows(std::move(out), sent, listed);
  // The neighbours' columns, streamed into the lane's line buffers.
  std::map<int, RayColumn> received;
  Stamp in{now, now};
  for (int q : from) {
    Stamp s;
    Message m = mailbox.take(message_key(after.index, kind), q, s, qk);
    in.first = std::max(in.first, s.first), in.last = std::max(in.last, s.last);
    for (RayColumn& c : m.columns) received[c.column] = std::move(c);
  }
  auto source = [&](int c) -> const RayColumn* {
    if (c < 0 || c >= src.x.count) return nullptr;
    if (const RayColumn* own = old_bank.find(c)) return own;
    auto it = received.find(c);
    return it == received.end() ? nullptr : &it->second;
  };
  long long own = 0;
  for (int j = 0; j < dst.x.count; ++j) {
    if (after.owner[static_cast<std::size_t>(j)] != id_) continue;
    ++own;
    RayColumn& out = new_bank.create(j);
    int t[3];
    taps(j, t);
    if (!f2b) {
      const RayColumn* cols[3] = {source(t[0]), source(t[1]), source(t[2])};
      for (int jy = 0; jy < dst.y.count; ++jy) {
        const int cy = 2 * (dst.y.first + jy) - src.shift_y - src.y.first;
        hw::MergeWindow w;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = 0; dx < 3; ++dx) {
            const int row = cy + dy;
            hw::Rgba16& tap = w.tap[(dy + 1) * 3 + dx];
            tap = {};
            if (cols[dx] && row >= 0 && row < src.y.count)
              tap = cols[dx]->rays[static_cast<std::size_t>(row)];
          }
        }
        out.rays[static_cast<std::size_t>(jy)] = hw::bartlett_filter(w, f);
      }
    } else {
      const RayColumn* cols[2] = {source(t[0]), source(t[1])};
      for (int jy = 0; jy < dst.y.count; ++jy) {
        int py[2];
        hw::split_parents(dst.y.first + jy, dst.shift_y, py);
        hw::SplitWindow w;
        for (int iy = 0; iy < 2; ++iy) {
          const int row = py[iy] - src.y.first;
          for (int ix = 0; ix < 2; ++ix) {
            hw::Rgba16& tap = w.tap[iy * 2 + ix];
            tap = {};
            if (cols[ix] && row >= 0 && row < src.y.count)
              tap.a = cols[ix]->front[static_cast<std::size_t>(row)];
          }
        }
        out.front[static_cast<std::size_t>(jy)] = hw::split_filter(w, f).a;
      }
    }
  }
  const long long slot_bits = design_.ray_bits() + (f2b ? design_.opacity_bits() : 0);
  note_high_water("resampler_line_buffers", 3 * static_cast<long long>(read.size()) * slot_bits);
  note_high_water("compositing_buffer", (old_bank.rays_held() + new_bank.rays_held()) * slot_bits);
  old_bank.reset(0, 0, f2b);
  bank_ = 1 - bank_;
  // The lane starts once the scan has counted the taps it needs and every one is in; it walks
  // the new window's columns, passing
  // one it does not own in a clock and filling one it owns a ray a clock plus its turn.
  const long long clocks = own * (static_cast<long long>(dst.y.count) * design_.timing.ii +
                                  design_.timing.column_turn(f2b)) +
                           (dst.x.count - own) + design_.timing.resampler;
  const sc_time start = std::max({now, in.last, listed});
  const sc_time end = start + cycles(clocks);
  counters_.resample += end - now;
  return end;
}

Pe::PartOut Pe::write_columns(int region, bool baseplane, tlm_utils::tlm_quantumkeeper& qk) {
  RayBank& bank = banks_[bank_];
  const sc_time start = clock_of(qk);
  const int bits = job_->regs->formats.accum_bits, bytes = design_.ray_bytes();
  // A region's part goes whole to its place; the baseplane, the strip's own rows of it.
  const FrameJob::BaseplaneOut& out = job_->out;
  const int from = baseplane ? out.rows_from : 0, rows = baseplane ? out.rows : bank.rows();
  std::vector<Gather::Run> runs;
  std::vector<unsigned char> data;
  std::vector<const RayColumn*> held;
  for (int kx = 0; kx < bank.columns(); ++kx) {
    if (const RayColumn* c = bank.find(kx)) held.push_back(c);
  }
  data.resize(held.size() * static_cast<std::size_t>(rows) * bytes);
  std::size_t at = 0;
  for (const RayColumn* c : held) {
    const std::uint64_t address =
        baseplane ? out.address(c->column, bytes)
                  : job_->part_base[static_cast<std::size_t>(region)] +
                        static_cast<std::uint64_t>(c->column) * bank.rows() * bytes;
    runs.push_back({address, static_cast<std::uint32_t>(rows * bytes)});
    for (int k = from; k < from + rows; ++k) {
      pack_ray(c->rays[static_cast<std::size_t>(k)], bits, &data[at], bytes), at += bytes;
    }
  }
  // The columns leave the bank a ray a clock, streaming to DRAM as they are read.
  const sc_time read = start + cycles(static_cast<long long>(held.size()) * rows);
  return {read, std::max(read, dram_access(tlm::TLM_WRITE_COMMAND, std::move(runs), data, qk))};
}

Pe::PartOut Pe::end_region_f2b(int region, tlm_utils::tlm_quantumkeeper& qk) {
  RayBank& bank = banks_[bank_];
  const hw::Formats& f = job_->regs->formats;
  for (int kx = 0; kx < bank.columns(); ++kx) {
    RayColumn* c = bank.find(kx);
    if (!c) continue;
    for (std::size_t k = 0; k < c->rays.size(); ++k) {
      c->front[k] = hw::opacity_through(c->front[k], c->rays[k].a, f);
    }
  }
  // The part leaves through the bank's read port once every PE has finished the region, and
  // the resample lane, which needs that port, starts once every PE's part has left.
  part_barrier_.arrive(2 * region, clock_of(qk));
  advance_to(qk, part_barrier_.await(2 * region, qk));
  PartOut out = write_columns(region, false, qk);
  part_barrier_.arrive(2 * region + 1, out.read);
  out.read = part_barrier_.await(2 * region + 1, qk);
  return out;
}

void Pe::compositor_thread() {
  tlm_utils::tlm_quantumkeeper qk;
  int frames = 0;
  while (true) {
    await_frame(frames, qk);
    const FrameJob& job = *job_;
    const hw::FrameRegisters& regs = *job.regs;
    const hw::Formats& f = regs.formats;
    const bool f2b = regs.front_to_back;
    const int ii = design_.timing.ii;
    const sc_time latency = cycles(design_.timing.compositor);
    const long long slot_bits = design_.ray_bits() + (f2b ? design_.opacity_bits() : 0);
    std::bernoulli_distribution stall(job.stall_probability);
    std::uniform_int_distribution<int> stall_length(1, job.max_stall_cycles);
    Stamp ps;
    PlanPtr plan = plans_.get(ps, qk);
    begin_window(*plan);
    // The resample lane clears the first window's columns this PE owns, a ray a clock (and a
    // clock to pass each column it does not), before the first slice issues.
    {
      const hw::RegionRegisters& first = regs.regions[static_cast<std::size_t>(plan->region)];
      long long own = 0;
      for (int kx = 0; kx < first.x.count; ++kx)
        own += plan->owner[static_cast<std::size_t>(kx)] == id_;
      const long long clocks = own * (first.y.count + 2) + (first.x.count - own) + 1;
      sequencer_.moved(0, clock_of(qk) + cycles(clocks));
    }
    Stamp incoming{clock_of(qk), clock_of(qk)};  // what this slice's rays wait for
    for (int k = 0; k < job.slices; ++k) {
      RayBank& bank = banks_[bank_];
      note_high_water("compositing_buffer", bank.rays_held() * slot_bits);
      // The migration sender reads a row once it is written back: from the first row's end.
      sc_time first_row = clock_of(qk);
      bool first = true, first_written = false;
      while (true) {
        Stamp s;
        ColourBurst b = colours_.get(s, qk);
        if (b.end) break;
        if (first) {
          if (incoming.first > clock_of(qk)) counters_.wait_links += incoming.first - clock_of(qk);
          advance_to(qk, incoming.first);
          first = false;
        }
        const std::size_t n = b.colours.size();
        const int ky = b.ky;
        for (std::size_t i = 0; i < n; ++i) {
          RayColumn* col = bank.find(b.plan->own[i]);
          if (!col) SC_REPORT_FATAL("erp/pe", "compositor: a ray column is not in this PE's bank");
          hw::Rgba16& ray = col->rays[static_cast<std::size_t>(ky)];
          // The termination test: a ray opaque enough stops sampling (no sample is taken).
          if (f2b && hw::opacity_through(col->front[static_cast<std::size_t>(ky)], ray.a, f) >=
                         regs.termination_opacity) {
            continue;
          }
          ++counters_.samples;
          if (b.transparent[i]) continue;
          ray = f2b ? hw::composite_f2b(ray, b.colours[i], f)
                    : hw::composite_b2f(ray, b.colours[i], f);
        }
        const sc_time start = clock_of(qk);
        sc_time end = std::max(start + cycles(static_cast<long long>(n) * ii), s.last);
        if (job.stall_probability > 0 && stall(rng_)) {
          const int c = stall_length(rng_);
          counters_.injected_stall_cycles += c;
          end += cycles(c);
        }
        advance_to(qk, end);
        if (!first_written) first_row = end + latency, first_written = true;
      }
      counters_.slice_composited.push_back(clock_of(qk));
      if (incoming.last > clock_of(qk)) counters_.wait_links += incoming.last - clock_of(qk);
      advance_to(qk, incoming.last);
      const sc_time done = clock_of(qk) + latency;
      // Progress (a signal write, so a sync) only after the transition below has been reported:
      // a PE waiting at the barrier would otherwise resume at this PE's later time.
      auto report_slice = [&] {
        if (id_ == 0 && job.on_slice) {
          qk.sync();
          job.on_slice(k, counters_.samples);
        }
      };
      if (k + 1 == job.slices) {
        report_slice();
        advance_to(qk, done);
        break;
      }
      PlanPtr next = plans_.get(ps, qk);
      if (next->region == plan->region) {
        // The issuer lists the columns leaving once this slice has started and the next one's
        // positions are in: a column a clock through the new window (pe.sv's ray_issuer).
        const sc_time listed = std::max(sequencer_.go(k, qk), ps.first) +
                               cycles(static_cast<long long>(next->x.size()) * ii);
        incoming = migrate(*plan, *next, {first_row, done}, listed, qk);
        // (One PE moves nothing: the sequencer does not wait for this within a region.)
        sequencer_.moved(k + 1, std::max(incoming.last, done));
      } else {
        advance_to(qk, done);
        Stamp taps_from{first_row, done};
        if (f2b) {
          // The bank's read port is the part's until it has left: the split's taps go after.
          const sc_time out = end_region_f2b(plan->region, qk).read;
          advance_to(qk, out);
          taps_from = {out, out};
        }
        // The issuer's scan at a boundary looks at each old column once for each new column
        // that may tap it: twice for a merge, three times for a split.
        const sc_time listed = std::max(sequencer_.go(k, qk), ps.first) +
                               cycles(static_cast<long long>(f2b ? 3 : 2) *
                                      static_cast<long long>(plan->x.size()) * ii);
        const sc_time ready = resample(*plan, *next, taps_from, listed, qk);
        incoming = {ready, ready};
        sequencer_.moved(k + 1, ready);
      }
      report_slice();
      plan = next;
    }
    // The frame's result in DRAM: back to front the baseplane, front to back the last part
    // (the combine unit beside the PEs takes the parts from there).
    const sc_time end =
        f2b ? end_region_f2b(plan->region, qk).written : write_columns(0, true, qk).written;
    advance_to(qk, end);
    counters_.done = end;
    note_high_water("row_fifos", rows_.high_water_bits());
    note_high_water("sample_fifos", samples_.high_water_bits());
    note_high_water("colour_fifos", colours_.high_water_bits());
    done_.publish(0, end);
    qk.sync();
  }
}

}  // namespace erp::tlm_model
