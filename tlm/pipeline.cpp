#include "tlm/pipeline.h"

#include <algorithm>
#include <cstring>

#include "tlm/staged_slice.h"

namespace erp::tlm_model {

std::ostream& operator<<(std::ostream& os, const Scanline& s) {
  return os << "scanline(kind " << static_cast<int>(s.kind) << ", region " << s.region << ", row "
            << s.row << ")";
}

Pipeline::Pipeline(sc_core::sc_module_name name, ControlBlock& control,
                   const PipelineConfig& config)
    : sc_core::sc_module(name),
      memory("memory"),
      baseplane_port("baseplane_port"),
      control_(control),
      config_(config),
      scanlines_("scanlines", std::max(1, config.fifo_depth)),
      rng_(config.seed) {
  counters_.pe_busy.assign(config_.pes, 0);
  counters_.link_words.assign(config_.pes, 0);
  if (config_.kernels) {
    runner_ = std::make_unique<StageRunner>(*config_.kernels, config_.params);
  }
  baseplane_port.register_b_transport(this, &Pipeline::baseplane_transport);
  SC_THREAD(fetcher);
  SC_THREAD(pe_array);
}

void Pipeline::fetch_slice(int z, tlm_utils::tlm_quantumkeeper& qk) {
  if (std::find(resident_.begin(), resident_.end(), z) != resident_.end()) return;
  const std::size_t words = static_cast<std::size_t>(slices_.dims[0]) * slices_.dims[1];
  tlm::tlm_generic_payload trans;
  trans.set_command(tlm::TLM_READ_COMMAND);
  trans.set_address(static_cast<std::uint64_t>(z) * words * sizeof(std::uint16_t));
  trans.set_data_ptr(reinterpret_cast<unsigned char*>(&slices_.words[z * words]));
  trans.set_data_length(static_cast<unsigned>(words * sizeof(std::uint16_t)));
  trans.set_streaming_width(trans.get_data_length());
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = qk.get_local_time();
  memory->b_transport(trans, delay);
  if (trans.is_response_error()) SC_REPORT_FATAL("erp/pipeline", "volume memory read failed");
  qk.set(delay);
  ++counters_.slice_fetches;
  counters_.slice_bytes += static_cast<long long>(words * config_.params.voxel_word_bytes);
  resident_.push_back(z);
}

void Pipeline::fetcher() {
  wait(control_.start);
  counters_.start_time = sc_core::sc_time_stamp();
  regs_ = decode_frame(control_.frame_words());
  tables_ = std::make_unique<hw::ShaderTables>();
  decode_tables(control_.table_words(), regs_.formats, *tables_);
  for (int a = 0; a < 3; ++a) slices_.dims[a] = regs_.dims[a];
  slices_.words.assign(static_cast<std::size_t>(regs_.dims[0]) * regs_.dims[1] * regs_.dims[2], 0);
  engine_ = std::make_unique<hw::FrameEngine>(regs_, *tables_, slices_);
  if (runner_) {
    engine_->set_merge_kernel([this](const std::vector<hw::MergeWindow>& windows,
                                     hw::Rgba16* rays) { merge_through_kernels(windows, rays); });
  }
  frame_loaded_.notify(sc_core::SC_ZERO_TIME);

  tlm_utils::tlm_quantumkeeper qk;
  qk.reset();
  const int nz = regs_.dims[2];
  const bool stencil = regs_.shader.phong;
  auto push = [&](const Scanline& s) {
    if (scanlines_.num_free() == 0) {
      qk.sync();
      const sc_core::sc_time before = sc_core::sc_time_stamp();
      scanlines_.write(s);
      counters_.blocked_cycles +=
          static_cast<long long>((sc_core::sc_time_stamp() - before) / cycles(1));
    } else {
      scanlines_.write(s);
    }
    counters_.fifo_max = std::max(counters_.fifo_max, scanlines_.num_available() + 1);
  };
  for (int step = 0; step < engine_->regions(); ++step) {
    const int region = engine_->region_at(step);
    const hw::RegionRegisters& r = regs_.regions[region];
    push({Scanline::Kind::kBeginRegion, region, nullptr, 0, 0});
    hw::AxisStepper sx(r.step_x), sy(r.step_y);
    std::vector<StepperBurst> axes;
    if (runner_) step_region(r, engine_->slice_count(region), axes, qk);
    for (int n = 0; n < engine_->slice_count(region); ++n) {
      const int z = engine_->slice_at(region, n);
      if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
      // The slice buffer keeps z-1, z, z+1 for the gradient stencil (z alone without shading).
      const int lo = stencil ? std::max(0, z - 1) : z, hi = stencil ? std::min(nz - 1, z + 1) : z;
      resident_.erase(std::remove_if(resident_.begin(), resident_.end(),
                                     [&](int s) { return s < lo || s > hi; }),
                      resident_.end());
      for (int s = lo; s <= hi; ++s) fetch_slice(s, qk);
      counters_.slices_resident_max =
          std::max(counters_.slices_resident_max, static_cast<int>(resident_.size()));
      auto work = std::make_shared<hw::SliceWork>();
      if (runner_) {
        // The stepper ran the region already: this slice's positions along each axis.
        work->z = z;
        work->x.assign(axes[0].positions.begin() + static_cast<std::ptrdiff_t>(n) * r.x.count,
                       axes[0].positions.begin() + static_cast<std::ptrdiff_t>(n + 1) * r.x.count);
        work->y.assign(axes[1].positions.begin() + static_cast<std::ptrdiff_t>(n) * r.y.count,
                       axes[1].positions.begin() + static_cast<std::ptrdiff_t>(n + 1) * r.y.count);
        hw::find_in_volume_window(*work);
      } else {
        hw::prepare_slice(r, sx, sy, regs_.formats, z, *work);
      }
      if (stencil && work->rows() > 0) {
        const std::size_t voxels = static_cast<std::size_t>(slices_.dims[0]) * slices_.dims[1];
        work->gx.resize(voxels), work->gy.resize(voxels), work->gz.resize(voxels);
        hw::gradient_rows(slices_, z, 0, slices_.dims[1], *work);
      }
      qk.sync();  // the scanlines leave once their slices are in the buffer
      current_slice.write(z);
      const int rows = static_cast<int>(work->rows());
      if (runner_ && rows > 0) {
        push({Scanline::Kind::kRow, region, work, 0, rows});  // the kernels take whole slices
      } else {
        for (int row = 0; row < rows; ++row)
          push({Scanline::Kind::kRow, region, work, row, row + 1});
      }
    }
    push({Scanline::Kind::kEndRegion, region, nullptr, 0, 0});
  }
  push({Scanline::Kind::kFinish, 0, nullptr, 0, 0});
  qk.sync();
}

void Pipeline::step_region(const hw::RegionRegisters& r, int slices,
                           std::vector<StepperBurst>& axes, tlm_utils::tlm_quantumkeeper& qk) {
  axes.assign(2, StepperBurst{});
  axes[0].regs = r.step_x;
  axes[1].regs = r.step_y;
  for (StepperBurst& a : axes) a.slices = slices;
  runner_->run(Stage::kStepper, axes, qk);
}

void Pipeline::merge_through_kernels(const std::vector<hw::MergeWindow>& windows,
                                     hw::Rgba16* rays) {
  // Output ray k is filtered by PE k mod P.
  const int P = config_.pes;
  std::vector<ResamplerBurst> lanes(P);
  for (std::size_t k = 0; k < windows.size(); ++k) lanes[k % P].windows.push_back(windows[k]);
  runner_->run(Stage::kResampler, lanes, *pe_time_);
  for (std::size_t k = 0; k < windows.size(); ++k) rays[k] = lanes[k % P].rays[k / P];
}

long long Pipeline::account_row(const hw::SliceWork& work, int row) {
  const int P = config_.pes;
  const hw::Formats& f = regs_.formats;
  const hw::RegionRegisters& r = regs_.regions[owner_region_];
  const int ky = work.y_first + row;
  std::vector<long long> per_pe(P, 0);
  for (int kx = work.x_first; kx <= work.x_last; ++kx) {
    const int pe = owning_pe(work.x[kx], regs_.dims[0], P, f);
    ++per_pe[pe];
    signed char& owner = owner_[static_cast<std::size_t>(ky) * r.x.count + kx];
    if (owner >= 0 && owner != pe) {
      // The ray's partial result moves to its new PE over the ring's nearest-neighbour links.
      int hop = pe - owner;
      if (hop > P / 2) hop -= P;
      if (hop < -P / 2) hop += P;
      const int step = hop > 0 ? 1 : -1;
      for (int p = owner; p != pe; p = (p + step + P) % P) {
        ++counters_.link_words[step > 0 ? p : (p - 1 + P) % P];
      }
      counters_.migration_words += std::abs(hop);
      counters_.max_hop = std::max(counters_.max_hop, std::abs(hop));
    }
    owner = static_cast<signed char>(pe);
  }
  long long busiest = 0;
  for (int p = 0; p < P; ++p) {
    counters_.pe_busy[p] += per_pe[p];
    busiest = std::max(busiest, per_pe[p]);
    counters_.slot_cycles += per_pe[p];
  }
  // One ray per PE every II clocks; the pipeline fills once per slice.
  const hw::PipelineParams& k = config_.params;
  long long fill = 0;
  if (row == 0) {
    fill = static_cast<long long>(k.stepper_latency + k.sampler_latency + k.shader_latency +
                                  k.compositor_latency);
    // Single-buffered banks: every PE loads the whole slice before its first sample.
    if (!k.slice_load_overlapped) fill += static_cast<long long>(regs_.dims[0]) * regs_.dims[1];
  }
  const long long busy = busiest * static_cast<long long>(k.pe_initiation_interval) + fill;
  counters_.compute_cycles += busy;
  return busy;
}

long long Pipeline::account_resample(int region) {
  const hw::RegionRegisters& r = regs_.regions[region];
  const int P = config_.pes;
  std::vector<signed char> next(static_cast<std::size_t>(r.x.count) * r.y.count, -1);
  long long c = 0;
  if (owner_region_ >= 0 && engine_->resampled_rays() > 0) {
    // Each output ray is computed where its centre (continued) ray lives; the x-neighbour taps
    // held by other PEs cross links. Rays with no centre in the old window start unowned.
    const hw::RegionRegisters& old = regs_.regions[owner_region_];
    const bool merge = !regs_.front_to_back;
    const int shift_x = merge ? old.shift_x : r.shift_x, shift_y = merge ? old.shift_y : r.shift_y;
    for (int jy = 0; jy < r.y.count; ++jy) {
      for (int jx = 0; jx < r.x.count; ++jx) {
        const int cx = merge ? 2 * (r.x.first + jx) - shift_x : ((r.x.first + jx + shift_x) >> 1);
        const int cy = merge ? 2 * (r.y.first + jy) - shift_y : ((r.y.first + jy + shift_y) >> 1);
        auto owner_at = [&](int kx, int ky) -> int {
          const int ix = kx - old.x.first, iy = ky - old.y.first;
          if (ix < 0 || iy < 0 || ix >= old.x.count || iy >= old.y.count) return -1;
          return owner_[static_cast<std::size_t>(iy) * old.x.count + ix];
        };
        const int home = owner_at(cx, cy);
        next[static_cast<std::size_t>(jy) * r.x.count + jx] = static_cast<signed char>(home);
        if (home < 0) continue;
        for (int dx = -1; dx <= 1; dx += 2) {
          const int other = owner_at(cx + dx, cy);
          if (other >= 0 && other != home) {
            ++counters_.merge_words;
            ++counters_.link_words[dx > 0 ? home : (home - 1 + P) % P];
          }
        }
      }
    }
    const long long ray_cycles = (engine_->resampled_rays() + P - 1) / P;
    c = ray_cycles + static_cast<long long>(config_.params.resampler_latency);
    counters_.resample_cycles += c;
  }
  owner_ = std::move(next);
  owner_region_ = region;
  counters_.window_rays_max =
      std::max(counters_.window_rays_max, static_cast<long long>(r.x.count) * r.y.count);
  return c;
}

void Pipeline::record_banks() {
  std::vector<long long> per_pe(config_.pes, 0);
  for (signed char o : owner_) {
    if (o >= 0) ++per_pe[o];
  }
  for (long long n : per_pe) counters_.bank_rays_max = std::max(counters_.bank_rays_max, n);
}

void Pipeline::pe_array() {
  wait(frame_loaded_);
  tlm_utils::tlm_quantumkeeper qk;
  qk.reset();
  std::bernoulli_distribution stall(config_.stall_probability);
  std::uniform_int_distribution<int> stall_length(1, config_.max_stall_cycles);
  int last_slice_z = -1;
  pe_time_ = &qk;
  if (runner_) counters_.table_cycles = runner_->kernels().load_tables(*tables_, regs_.shader, qk);
  while (true) {
    Scanline s;
    if (scanlines_.num_available() == 0) {
      qk.sync();
      const sc_core::sc_time before = sc_core::sc_time_stamp();
      s = scanlines_.read();
      counters_.starved_cycles +=
          static_cast<long long>((sc_core::sc_time_stamp() - before) / cycles(1));
    } else {
      s = scanlines_.read();
    }
    fifo_level.write(scanlines_.num_available());
    if (s.kind == Scanline::Kind::kFinish) break;
    switch (s.kind) {
      case Scanline::Kind::kBeginRegion:
        engine_->begin_region(s.region);  // in co-simulation the merge times itself
        if (const long long c = account_resample(s.region); !runner_) qk.inc(cycles(c));
        break;
      case Scanline::Kind::kEndRegion:
        engine_->end_region();
        record_banks();
        break;
      case Scanline::Kind::kRow: {
        if (s.work->z != last_slice_z) {
          if (last_slice_z >= 0) record_banks();
          last_slice_z = s.work->z;
          if (config_.progress) config_.progress(slices_done_++, regs_.dims[2]);
        }
        if (runner_) {
          counters_.samples += composite_slice(regs_, *tables_, slices_, *s.work, *engine_,
                                               config_.pes, *runner_, qk);
          for (int row = s.row; row < s.row_end; ++row) account_row(*s.work, row);
        } else {
          counters_.samples += engine_->composite(*s.work, s.row, s.row_end);
          qk.inc(cycles(account_row(*s.work, s.row)));
        }
        if (config_.stall_probability > 0 && stall(rng_)) {
          const int n = stall_length(rng_);
          counters_.stall_cycles += n;
          qk.inc(cycles(n));
          qk.sync();
        }
        samples_done.write(static_cast<double>(counters_.samples));
        break;
      }
      case Scanline::Kind::kFinish:
        break;
    }
    if (qk.need_sync()) qk.sync();
  }
  // Front to back, the parts are combined from the back: one merge and composite per boundary
  // (in co-simulation the merges time themselves).
  if (regs_.front_to_back && !runner_) {
    long long rays = 0;
    for (std::size_t i = 0; i + 1 < regs_.regions.size(); ++i) {
      rays += static_cast<long long>(regs_.regions[i].x.count) * regs_.regions[i].y.count;
    }
    const long long c = (rays + config_.pes - 1) / config_.pes +
                        static_cast<long long>(config_.params.resampler_latency) *
                            static_cast<long long>(regs_.regions.size() - 1);
    counters_.resample_cycles += c;
    qk.inc(cycles(c));
  }
  baseplane_ = engine_->finish();
  qk.sync();
  if (runner_) counters_.stages = runner_->tallies();
  counters_.end_time = sc_core::sc_time_stamp();
  control_.set_done();
}

void Pipeline::baseplane_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const std::uint64_t address = trans.get_address();
  const unsigned length = trans.get_data_length();
  const std::size_t bytes = baseplane_.size() * sizeof(hw::Rgba16);
  if (!trans.is_read() || address + length > bytes) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  std::memcpy(trans.get_data_ptr(),
              reinterpret_cast<const unsigned char*>(baseplane_.data()) + address, length);
  counters_.baseplane_bytes +=
      static_cast<long long>(length / sizeof(hw::Rgba16) * config_.params.ray_word_bytes);
  delay += cycles(static_cast<long long>(length / sizeof(hw::Rgba16) / config_.pes));
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace erp::tlm_model
