// The PE's ray path: stepper -> sampler -> shader, scanline burst by scanline burst.
#include <algorithm>

#include "tlm/ownership.h"
#include "tlm/pe.h"

namespace erp::tlm_model {

int Pe::owner_of(const hw::AxisPosition& x) const {
  const hw::FrameRegisters& regs = *job_->regs;
  return owning_pe(x, regs.dims[0], design_.pes, regs.formats.weight_bits);
}

PlanPtr Pe::make_plan(int index, std::unique_ptr<hw::AxisStepper>& sx,
                      std::unique_ptr<hw::AxisStepper>& sy) {
  const FrameJob& job = *job_;
  const hw::FrameRegisters& regs = *job.regs;
  auto plan = std::make_shared<SlicePlan>();
  plan->index = index;
  plan->z = job.z_of(index);
  plan->region = job.region_of[index];
  plan->first_of_region = index == 0 || job.region_of[index - 1] != plan->region;
  const hw::RegionRegisters& r = regs.regions[plan->region];
  if (plan->first_of_region) {
    sx = std::make_unique<hw::AxisStepper>(r.step_x);
    sy = std::make_unique<hw::AxisStepper>(r.step_y);
  } else {
    sx->next_slice(r.step_x);
    sy->next_slice(r.step_y);
  }
  plan->x.resize(static_cast<std::size_t>(r.x.count));
  plan->y.resize(static_cast<std::size_t>(r.y.count));
  hw::step_axis(r.step_x, *sx, regs.formats, plan->x.data());
  hw::step_axis(r.step_y, *sy, regs.formats, plan->y.data());
  hw::SliceWork window;
  window.x = plan->x;  // the in-volume run of each axis, as the golden model finds it
  window.y = plan->y;
  hw::find_in_volume_window(window);
  plan->x_first = window.x_first, plan->x_last = window.x_last;
  plan->y_first = window.y_first, plan->y_last = window.y_last;
  plan->owner.resize(plan->x.size());
  for (std::size_t kx = 0; kx < plan->x.size(); ++kx) {
    plan->owner[kx] = static_cast<std::int8_t>(owner_of(plan->x[kx]));
  }
  for (int kx = plan->x_first; kx <= plan->x_last; ++kx) {
    if (plan->owner[static_cast<std::size_t>(kx)] == id_) plan->own.push_back(kx);
  }
  return plan;
}

void Pe::stepper_thread() {
  tlm_utils::tlm_quantumkeeper qk;
  int frames = 0;
  while (true) {
    await_frame(frames, qk);
    const FrameJob& job = *job_;
    const int ii = design_.timing.ii;
    std::unique_ptr<hw::AxisStepper> sx, sy;
    // The two axis steppers fill a slice's positions while the rays of the slice before issue.
    sc_time positions = clock_of(qk);
    for (int k = 0; k < job.slices; ++k) {
      PlanPtr plan = make_plan(k, sx, sy);
      positions += cycles(static_cast<long long>(std::max(plan->x.size(), plan->y.size())) * ii +
                          design_.timing.stepper);
      plans_.put(plan, {positions, positions}, qk);
      advance_to(qk, positions);
      const long long n = static_cast<long long>(plan->own.size());
      if (n > 0) {
        for (int ky = plan->y_first; ky <= plan->y_last; ++ky) {
          const sc_time t = clock_of(qk);
          const sc_time held = rows_.put({plan, ky, false}, {t, t + cycles(n * ii)}, qk);
          advance_to(qk, t + held + cycles(n * ii));
        }
      }
      rows_.put({plan, 0, true}, {clock_of(qk), clock_of(qk)}, qk);
    }
  }
}

void Pe::sampler_thread() {
  tlm_utils::tlm_quantumkeeper qk;
  int frames = 0;
  while (true) {
    await_frame(frames, qk);
    const FrameJob& job = *job_;
    const hw::FrameRegisters& regs = *job.regs;
    const hw::Formats& f = regs.formats;
    const int P = design_.pes, nx = regs.dims[0], ny = regs.dims[1];
    const int planes = design_.double_banks ? 2 : 1;
    const bool phong = regs.shader.phong;
    const int ii = design_.timing.ii;
    const sc_time latency = cycles(design_.timing.sampler);
    int current = -1;
    bool bank_fault_pending = job.fault.kind == FaultPlan::Kind::kBank && id_ == 0;
    while (true) {
      Stamp s;
      RowBurst b = rows_.get(s, qk);
      const SlicePlan& plan = *b.plan;
      if (plan.index != current) {
        // A slice starts on every PE together, once its banks are in.
        current = plan.index;
        const sc_time before = clock_of(qk);
        const sc_time banks = std::max(before, ready_.await(current, qk));
        const sc_time go = std::max(banks, sequencer_.go(current, qk));
        // Past every PE's issue of the slice before, the barrier waits for the columns moving
        // into this slice: the ring's share (between regions the lane's, counted as resample).
        const sc_time issued = std::min(go, std::max(banks, sequencer_.issued_by(current)));
        const bool moving = current > 0 && !plan.first_of_region;
        counters_.wait_banks += banks - before;
        counters_.wait_barrier += (moving ? issued : go) - banks;
        if (moving) counters_.wait_links += go - issued;
        advance_to(qk, go);
      }
      if (b.end) {
        const sc_time t = clock_of(qk);
        sampled_.publish(current, t + latency);
        sequencer_.issued(current, t);
        samples_.put({b.plan, 0, true, {}, {}}, {t + latency, t + latency}, qk);
        if (current == job.slices - 1) break;
        continue;
      }
      const VoxelSlot& own = own_[current % 3];
      const VoxelSlot& right = right_[current % design_.right_column_slots()];
      const GradientPlane& grad = gradient_[current % planes];
      const GradientPlane& right_grad = right_gradient_[current % planes];
      const std::size_t n = plan.own.size();
      SampleBurst out{b.plan, b.ky, false, std::vector<std::uint16_t>(n), {}};
      if (phong) out.gradients.resize(n);
      const hw::AxisTap ty = hw::axis_tap(plan.y[static_cast<std::size_t>(b.ky)].weighted, ny, f);
      // A strip's slot holds the rows its rays reach: a footprint outside it is a model error.
      if (own.at(0, ty.index) < 0 || own.at(0, ty.index + 1) < 0) {
        SC_REPORT_FATAL("erp/pe", "sampler: a footprint's rows are not in the column banks");
      }
      if (bank_fault_pending && current >= job.fault.slice) {
        // One bit of one column-bank word flips: the voxel a ray of this burst weighs most
        // (within a tenth of a voxel of it on both axes), so the sample it feeds changes.
        const int one = 1 << f.weight_bits;
        for (std::size_t i = 0; i < n && bank_fault_pending; ++i) {
          const hw::AxisTap tx =
              hw::axis_tap(plan.x[static_cast<std::size_t>(plan.own[i])].weighted, nx, f);
          if (10 * tx.weight >= one || 10 * ty.weight >= one) continue;
          own_[current % 3].v[static_cast<std::size_t>(own.at(tx.index / P, ty.index))] ^=
              static_cast<std::uint16_t>(1u << (f.voxel_bits - 1));
          bank_fault_pending = false;
          counters_.bank_fault_fired = true;
        }
      }
      for (std::size_t i = 0; i < n; ++i) {
        const hw::AxisTap tx =
            hw::axis_tap(plan.x[static_cast<std::size_t>(plan.own[i])].weighted, nx, f);
        // Own column x (rows iy, iy + 1) and its right neighbour x + 1, lined up in the banks.
        const std::size_t i0 = static_cast<std::size_t>(own.at(tx.index / P, ty.index)),
                          i1 = i0 + 1;
        out.samples[i] = static_cast<std::uint16_t>(hw::sample_voxels(
            own.v[i0], right.v[i0], own.v[i1], right.v[i1], tx.weight, ty.weight, f));
        if (phong) {
          for (int c = 0; c < 3; ++c) {
            out.gradients[i][c] =
                hw::sample_gradient(grad.g[i0][c], right_grad.g[i0][c], grad.g[i1][c],
                                    right_grad.g[i1][c], tx.weight, ty.weight, f);
          }
        }
      }
      const sc_time start = clock_of(qk);
      const sc_time issued = std::max(start + cycles(static_cast<long long>(n) * ii), s.last);
      counters_.busy += cycles(static_cast<long long>(n) * ii);
      counters_.rays_issued += static_cast<long long>(n);
      const sc_time held = samples_.put(std::move(out), {start + latency, issued + latency}, qk);
      counters_.wait_downstream += held;
      advance_to(qk, issued + held);
    }
  }
}

void Pe::shader_thread() {
  tlm_utils::tlm_quantumkeeper qk;
  int frames = 0;
  while (true) {
    await_frame(frames, qk);
    const FrameJob& job = *job_;
    const hw::FrameRegisters& regs = *job.regs;
    const hw::Formats& f = regs.formats;
    // The tables loaded through the table port before the frame's job started (pe_array.cpp).
    tables_ = *job.tables;
    const int ii = design_.timing.ii;
    const sc_time latency = cycles(design_.timing.shader + design_.timing.test);
    while (true) {
      Stamp s;
      SampleBurst b = samples_.get(s, qk);
      if (b.end) {
        const sc_time t = clock_of(qk);
        const bool last = b.plan->index == job.slices - 1;
        colours_.put({b.plan, 0, true, {}, {}}, {t + latency, t + latency}, qk);
        if (last) break;
        continue;
      }
      const std::size_t n = b.samples.size();
      ColourBurst out{b.plan, b.ky, false, std::vector<hw::Rgba16>(n),
                      std::vector<std::uint8_t>(n)};
      const std::int32_t none[3] = {0, 0, 0};
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint16_t sample = b.samples[i];
        // The transparency test: nothing to shade or add.
        if (tables_.rgba[sample][3] == 0) {
          out.transparent[i] = 1;
          continue;
        }
        out.colours[i] = hw::shade_sample(sample, regs.shader.phong ? b.gradients[i].data() : none,
                                          tables_, regs.shader, f);
      }
      const sc_time start = clock_of(qk);
      const sc_time end = std::max(start + cycles(static_cast<long long>(n) * ii), s.last);
      const sc_time held = colours_.put(std::move(out), {start + latency, end + latency}, qk);
      advance_to(qk, end + held);
    }
  }
}

}  // namespace erp::tlm_model
