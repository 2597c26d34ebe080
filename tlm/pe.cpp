#include "tlm/pe.h"

#include <algorithm>

namespace erp::tlm_model {

Pe::Pe(sc_core::sc_module_name name, int id, const DesignPoint& design, Ring& ring,
       SliceSequencer& sequencer, Barrier& part_barrier)
    : sc_core::sc_module(name),
      dram("dram"),
      shares("shares", 1),
      // Every kind from every PE, for the slices a sender may run ahead (its three column-bank
      // slots and the one being composited).
      mailbox(std::string(name) + ".mailbox", kMessageKinds * design.pes * 4),
      id_(id),
      design_(design),
      ring_(ring),
      sequencer_(sequencer),
      part_barrier_(part_barrier),
      period_(design.period_ns(), sc_core::SC_NS),
      rows_("rows", design.fifo_depth,
            [](const RowBurst& b) {
              return b.end ? 0 : static_cast<long long>(b.plan->own.size()) * kRowBeatBits;
            }),
      samples_("samples", design.fifo_depth,
               [this](const SampleBurst& b) {
                 // Unshaded, the beat carries no gradient.
                 const long long beat =
                     b.gradients.empty() ? design_.voxel_bits() : design_.sample_beat_bits();
                 return static_cast<long long>(b.samples.size()) * beat;
               }),
      colours_("colours", design.fifo_depth,
               [this](const ColourBurst& b) {
                 return static_cast<long long>(b.colours.size()) * design_.colour_beat_bits();
               }),
      plans_("plans", 4) {
  SC_THREAD(load_thread);
  SC_THREAD(stepper_thread);
  SC_THREAD(sampler_thread);
  SC_THREAD(shader_thread);
  SC_THREAD(compositor_thread);
}

void Pe::begin_frame(const FrameJob* job, bool first) {
  job_ = job;
  frame_seen_ = job->frame;
  if (first) {
    counters_ = {};
    mailbox.reset_high_water();
  }
  ready_.clear();
  sampled_.clear();
  done_.clear();
  rng_.seed(job->seed * 1000003ull + static_cast<unsigned long long>(id_));
  rows_.reset_high_water();
  samples_.reset_high_water();
  colours_.reset_high_water();
  frame_event_.notify(sc_core::SC_ZERO_TIME);
}

void Pe::await_frame(int& done_frames, tlm_utils::tlm_quantumkeeper& qk) {
  while (frame_seen_ < done_frames) sc_core::wait(frame_event_);
  ++done_frames;
  qk.reset();
  advance_to(qk, job_->start);
}

sc_time Pe::await_done(tlm_utils::tlm_quantumkeeper& qk) { return done_.await(0, qk); }

void Pe::note_high_water(const char* structure, long long bits) {
  long long& h = counters_.high_water_bits[structure];
  h = std::max(h, bits);
}

sc_time Pe::dram_access(tlm::tlm_command command, std::vector<Gather::Run> runs,
                        std::vector<unsigned char>& bytes, tlm_utils::tlm_quantumkeeper& qk) {
  std::uint64_t total = 0;
  for (const Gather::Run& r : runs) total += r.bytes;
  bytes.resize(total);
  if (runs.empty()) return clock_of(qk);
  return gathered_transport(dram, command, std::move(runs), bytes.data(), total,
                            qk.get_local_time(), "erp/pe");
}

// ---------------------------------------------------------------------------- load
void Pe::load_thread() {
  tlm_utils::tlm_quantumkeeper qk;
  int frames = 0;
  while (true) {
    await_frame(frames, qk);
    const FrameJob& job = *job_;
    const hw::FrameRegisters& regs = *job.regs;
    const int P = design_.pes, n = job.slices;
    const bool shading = regs.shader.phong;
    const int planes = design_.double_banks ? 2 : 1;
    const int right_slots = design_.right_column_slots();
    const int used_own = shading ? 3 : (design_.double_banks ? 2 : 1);
    const int nx = regs.dims[0];
    columns_ = (nx - id_ + P - 1) / P;
    const int ny = regs.dims[1];
    for (auto& s : own_) s.index = -1;
    gradient_done_.assign(static_cast<std::size_t>(n), sc_core::SC_ZERO_TIME);
    std::vector<Stamp> halo(static_cast<std::size_t>(n));  // both neighbours' columns in
    sc_time gradient_free = job.start;
    const int right_from = (id_ + 1) % P, left_from = (id_ - 1 + P) % P;
    const int right_shift = id_ == P - 1 ? 1 : 0, left_shift = id_ == 0 ? 1 : 0;
    // Neighbour columns lined up with this PE's: x + 1 and x - 1 of each own column x (the
    // neighbours hold the same rows of the same slice).
    auto line_up = [&](const std::vector<std::uint16_t>& sent, const VoxelSlot& mine, int shift,
                       bool right, VoxelSlot& into) {
      into.index = mine.index, into.z = mine.z, into.row0 = mine.row0, into.rows = mine.rows;
      into.v.assign(mine.v.size(), 0);
      const int rows = mine.rows;
      const int sender_columns = rows > 0 ? static_cast<int>(sent.size()) / rows : 0;
      for (int lx = 0; lx < columns_; ++lx) {
        const int c = right ? lx + shift : lx - shift;
        if (c < 0 || c >= sender_columns) continue;
        std::copy_n(&sent[static_cast<std::size_t>(c) * rows], rows,
                    &into.v[static_cast<std::size_t>(lx) * rows]);
      }
    };
    // The gradient unit over slice `index`, as the next slice streams in (or alone).
    auto gradients = [&](int index, Stamp with) {
      const int z = job.z_of(index), nz = regs.dims[2];
      auto slot_of = [&](int zz) -> const VoxelSlot& {
        for (const VoxelSlot& s : own_) {
          if (s.z == zz && s.index >= 0) return s;
        }
        SC_REPORT_FATAL("erp/pe", "gradient: a slice of the stencil is not in the column banks");
        return own_[0];
      };
      const VoxelSlot& here = slot_of(z);
      const VoxelSlot& before = slot_of(z > 0 ? z - 1 : z);
      const VoxelSlot& after = slot_of(z < nz - 1 ? z + 1 : z);
      const std::size_t voxels = here.v.size();
      sc_time start = std::max({gradient_free, with.first, halo[index].first});
      if (index >= planes) start = std::max(start, sampled_.await(index - planes, qk));
      const sc_time end =
          std::max({start + cycles(static_cast<long long>(voxels) * design_.timing.ii), with.last,
                    halo[index].last}) +
          cycles(design_.timing.gradient);
      gradient_free = end;
      gradient_done_[index] = end;
      GradientPlane& plane = gradient_[index % planes];
      plane.row0 = here.row0, plane.rows = here.rows;
      plane.g.resize(voxels);
      const VoxelSlot& left = left_[index % 2];
      const VoxelSlot& right = right_[index % right_slots];
      const bool z_border = z == 0 || z == nz - 1;
      // A strip's slot ends short of the slice: its edge rows take the stencil's neighbour from
      // the slot, and the sampler never reads their gradients (strip_rows() holds a row more).
      const int first = here.row0, last = here.row0 + here.rows - 1;
      for (int lx = 0; lx < columns_; ++lx) {
        const int x = lx * P + id_;
        const bool x_border = x == 0 || x == nx - 1;
        for (int y = first; y <= last; ++y) {
          const std::size_t i = static_cast<std::size_t>(here.at(lx, y));
          const std::int32_t v_before = x > 0 ? left.v[i] : here.v[i];
          const std::int32_t v_after = x < nx - 1 ? right.v[i] : here.v[i];
          const int y0 = y > first ? y - 1 : y, y1 = y < last ? y + 1 : y;
          const long long b = before.at(lx, y), a = after.at(lx, y);
          plane.g[i] = {hw::gradient_component(v_before, v_after, x_border),
                        hw::gradient_component(here.v[static_cast<std::size_t>(here.at(lx, y0))],
                                               here.v[static_cast<std::size_t>(here.at(lx, y1))],
                                               y == 0 || y == ny - 1),
                        a < 0 || b < 0 ? 0
                                       : hw::gradient_component(
                                             before.v[static_cast<std::size_t>(b)],
                                             after.v[static_cast<std::size_t>(a)], z_border)};
        }
      }
      // The planes held now: this one and, double-banked, the one before.
      auto held_planes = [&](const std::array<GradientPlane, 2>& p) {
        long long held = static_cast<long long>(voxels);
        if (planes == 2 && index >= 1) held += static_cast<long long>(p[(index - 1) % 2].g.size());
        return held * 3 * design_.gradient_bits();
      };
      note_high_water("gradient_planes", held_planes(gradient_));
      // The right neighbour needs this plane for its footprints' x + 1 column.
      Message m;
      m.kind = MessageKind::kGradients;
      m.slice = index;
      m.gradients = plane.g;
      ring_.send(id_, -1, std::move(m), {start + cycles(design_.timing.gradient), end});
      Stamp gs;
      Message g = mailbox.take(message_key(index, MessageKind::kGradients), right_from, gs, qk);
      GradientPlane& into = right_gradient_[index % planes];
      into.row0 = here.row0, into.rows = here.rows;
      into.g.assign(voxels, {0, 0, 0});
      const int rows = here.rows;
      const int sender_columns = rows > 0 ? static_cast<int>(g.gradients.size()) / rows : 0;
      for (int lx = 0; lx < columns_; ++lx) {
        const int src = lx + right_shift;
        if (src >= sender_columns) continue;
        std::copy_n(&g.gradients[static_cast<std::size_t>(src) * rows], rows,
                    &into.g[static_cast<std::size_t>(lx) * rows]);
      }
      note_high_water("neighbour_gradients", held_planes(right_gradient_));
      ready_.publish(index, std::max({end, gs.last, halo[index].last}));
    };

    long long slot_voxels[3] = {0, 0, 0};  // what each column-bank slot holds now
    for (int k = 0; k < n; ++k) {
      // A bank slot for slice k: the slice `used_own` back must be sampled and, with shading,
      // out of the gradient stencil.
      sc_time free = clock_of(qk);
      if (k >= used_own) {
        free = std::max(free, sampled_.await(k - used_own, qk));
        if (shading) free = std::max(free, gradient_done_[k - used_own + 1]);
      }
      advance_to(qk, free);
      // The distributor writes straight into the bank: it streams the slice once every PE's is
      // free.
      bank_free.publish(job.slice_base + k, free);
      Stamp stamp;
      ColumnShare share = shares.get(stamp, qk);
      VoxelSlot& slot = own_[k % 3];
      slot.index = k, slot.z = share.z, slot.row0 = share.row0, slot.rows = share.rows;
      slot.v = std::move(share.voxels);
      const long long voxels = static_cast<long long>(slot.v.size());
      slot_voxels[k % 3] = voxels;
      long long held = 0;
      for (int u = 0; u < std::min(k + 1, used_own); ++u) held += slot_voxels[(k - u + 3) % 3];
      note_high_water("column_banks", held * design_.voxel_bits());
      for (int to : {+1, -1}) {
        Message m;
        m.kind = to > 0 ? MessageKind::kLeftColumns : MessageKind::kRightColumns;
        m.slice = k;
        m.voxels = slot.v;
        ring_.send(id_, to, std::move(m), stamp);
      }
      // The slice before, streamed with this one through the gradient unit.
      if (shading && k >= 1) gradients(k - 1, stamp);
      // Neighbour columns of slice k: x + 1 needs the sampler done with the slot's last slice.
      if (k >= right_slots) advance_to(qk, sampled_.await(k - right_slots, qk));
      Stamp rs, ls;
      Message r = mailbox.take(message_key(k, MessageKind::kRightColumns), right_from, rs, qk);
      line_up(r.voxels, slot, right_shift, true, right_[k % right_slots]);
      Message l = mailbox.take(message_key(k, MessageKind::kLeftColumns), left_from, ls, qk);
      line_up(l.voxels, slot, left_shift, false, left_[k % 2]);
      halo[k] = {std::max({stamp.first, rs.first, ls.first}),
                 std::max({stamp.last, rs.last, ls.last})};
      long long neighbours = 0;
      for (int u = 0; u < std::min(k + 1, 2); ++u) neighbours += left_[(k - u) % 2].v.size();
      for (int u = 0; u < std::min(k + 1, right_slots); ++u)
        neighbours += right_[(k - u) % right_slots].v.size();
      note_high_water("neighbour_columns", neighbours * design_.voxel_bits());
      advance_to(qk, stamp.last);
      if (!shading) ready_.publish(k, halo[k].last + cycles(1));
    }
    if (shading) gradients(n - 1, {clock_of(qk), clock_of(qk)});
  }
}

}  // namespace erp::tlm_model
