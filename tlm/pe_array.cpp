#include "tlm/pe_array.h"

#include <string>

#include "tlm/register_map.h"
#include "tlm/strip_rows.h"

namespace erp::tlm_model {

PeArray::PeArray(sc_core::sc_module_name name, const DesignPoint& design,
                 const VolumeLayout& layout, ControlBlock& control, Dram& dram)
    : sc_core::sc_module(name),
      design_(design),
      control_(control),
      dram_(dram),
      stream_("slice_stream", 1),
      fetcher_("fetcher", design, layout, stream_),
      combine_("combine", design) {
  ring_ = std::make_unique<Ring>(
      "ring", design, [this](int to, long long key, int from, Message&& m, Stamp s) {
        pes_[static_cast<std::size_t>(to)]->mailbox.deliver(key, from, std::move(m), s);
      });
  std::vector<TimedFifo<ColumnShare>*> ports;
  std::vector<TimedSignal*> banks_free;
  for (int p = 0; p < design.pes; ++p) {
    pes_.push_back(std::make_unique<Pe>(("pe" + std::to_string(p)).c_str(), p, design, *ring_,
                                        sequencer_, part_barrier_));
    pes_.back()->dram.bind(dram.socket);
    ports.push_back(&pes_.back()->shares);
    banks_free.push_back(&pes_.back()->bank_free);
  }
  fetcher_.dram.bind(dram.socket);
  combine_.dram.bind(dram.socket);
  distributor_ = std::make_unique<Distributor>("distributor", design, stream_, ports, banks_free);
  fetcher_.set_path(&distributor_->ready_for);
  SC_THREAD(control_thread);
}

void PeArray::trace(sc_core::sc_trace_file* file) {
  sc_core::sc_trace(file, slice_, "slice");
  sc_core::sc_trace(file, samples_, "samples");
}

void PeArray::control_thread() {
  tlm_utils::tlm_quantumkeeper qk;
  const sc_time period(design_.period_ns(), sc_core::SC_NS);
  while (true) {
    sc_core::wait(control_.start);
    qk.reset();
    const int sections = control_.sections();
    if (sections < 1 || sections > kMaxSections) {
      SC_REPORT_FATAL("erp/array", "the strip count register is out of range");
    }
    std::vector<SectionImage> strips;
    for (int s = 0; s < sections; ++s) strips.push_back(decode_section(control_.section_words(s)));
    tables_ = std::make_unique<hw::ShaderTables>();
    const TableEntries entries =
        decode_tables(control_.table_words(), strips.front().regs.formats, *tables_);
    // What the load writes into each PE's tables (the mark), from the entries it loads.
    table_bits_ = entries.rgba * design_.rgba_entry_bits() +
                  entries.reflectance * design_.reflectance_entry_bits();
    const sc_time frame_start = clock_of(qk);
    dram_.reset_counters();
    ring_->reset_counters();
    distributor_->reset_counters();
    // The shader's tables load first, an entry a clock through its table port; then each strip
    // in turn: its regions' registers a field a clock, a clock of ap_start, the strip through
    // the whole depth (and front to back the combine unit), its rows of the baseplane to DRAM.
    sc_time end = frame_start + (entries.rgba + entries.reflectance) * period;
    sc_time combine_busy;
    FrameCounters c;
    for (int s = 0; s < sections; ++s) {
      regs_ = std::make_unique<hw::FrameRegisters>(strips[static_cast<std::size_t>(s)].regs);
      const SectionImage& strip = strips[static_cast<std::size_t>(s)];
      auto job = std::make_unique<FrameJob>();
      job->frame = jobs_++;
      job->regs = regs_.get();
      job->tables = tables_.get();
      const long long loads = static_cast<long long>(regs_->regions.size()) * kRegionFields + 1;
      job->start = end + loads * period;
      job->slices = regs_->dims[2];
      job->slice_base = slices_done_;
      job->region_of.resize(static_cast<std::size_t>(job->slices));
      for (int i = 0; i < static_cast<int>(regs_->regions.size()); ++i) {
        const hw::RegionRegisters& r = regs_->regions[static_cast<std::size_t>(i)];
        for (int z = r.slice_first; z <= r.slice_last; ++z) {
          const int index = regs_->front_to_back ? z : job->slices - 1 - z;
          job->region_of[static_cast<std::size_t>(index)] = i;
        }
      }
      job->part_base = part_bases(*regs_);
      job->out = {strip.baseplane, strip.rows_from, strip.rows_to, strip.rows, strip.window_rows};
      // A fault fires in one strip, the middle one (the frame's centre, where the scene is).
      if (s == sections / 2) {
        job->fault = fault;
        if (fault.kind == FaultPlan::Kind::kLink) ring_->arm_link_fault(fault.slice);
      }
      job->stall_probability = stall_probability;
      job->seed = seed + static_cast<unsigned long long>(frame_) * kMaxSections +
                  static_cast<unsigned long long>(s);
      job->on_slice = [this, s, sections, slices = job->slices](int slice, long long samples) {
        slice_.write(slice);
        samples_.write(static_cast<double>(samples));
        if (progress) progress(s * slices + slice + 1, sections * slices);
      };
      std::vector<char> moves(static_cast<std::size_t>(job->slices), 1);
      for (std::size_t k = 1; k < moves.size(); ++k) {
        moves[k] = design_.pes > 1 || job->region_of[k] != job->region_of[k - 1];
      }
      sequencer_.begin_frame(design_.pes, job->slices, job->start,
                             design_.timing.sequencer * period, std::move(moves));
      part_barrier_.begin_frame(design_.pes, sc_core::SC_ZERO_TIME);
      job_ = std::move(job);
      // Unsectioned the fetcher reads whole slices; a strip, the rows its rays reach.
      fetcher_.begin_frame(regs_.get(), job_->start, job_->slice_base,
                           sections > 1 ? strip_rows(*regs_) : std::vector<host::RowSpan>{});
      for (auto& pe : pes_) pe->begin_frame(job_.get(), s == 0);
      end = job_->start;
      for (auto& pe : pes_) end = std::max(end, pe->await_done(qk));
      if (regs_->front_to_back) end = combine_.combine(*job_, end, qk, combine_busy);
      advance_to(qk, end);
      qk.sync();
      slices_done_ += job_->slices;
      c.fetcher.slices += fetcher_.counters().slices;
      c.fetcher.slabs += fetcher_.counters().slabs;
      c.fetcher.voxels += fetcher_.counters().voxels;
      c.fetcher.busy += fetcher_.counters().busy;
      c.fetcher.slab_high_water_bits =
          std::max(c.fetcher.slab_high_water_bits, fetcher_.counters().slab_high_water_bits);
    }
    c.start = frame_start;
    c.end = end;
    c.combine = combine_busy;
    c.dram = dram_.counters();
    c.distributor = distributor_->counters();
    c.links = ring_->links();
    c.max_hop = ring_->max_hop();
    c.non_neighbour_words = ring_->non_neighbour_words();
    c.fault_fired = ring_->fault_fired();
    for (auto& pe : pes_) {
      c.pes.push_back(pe->counters());  // a PE keeps its counters over a frame's strips
      const PeCounters& pc = c.pes.back();
      c.pes.back().mailbox_high_water = pe->mailbox.high_water();
      c.pes.back().mailbox_capacity = pe->mailbox.capacity();
      c.samples += pc.samples;
      for (const auto& [name, bits] : pc.high_water_bits) {
        long long& h = c.high_water_bits[name];
        h = std::max(h, bits);
      }
      c.high_water_bits["shader_tables"] = table_bits_;
      c.fault_fired = c.fault_fired || pc.bank_fault_fired || pc.owner_fault_fired;
      c.missing_columns += pc.missing_columns;
      c.stray_columns += pc.stray_columns;
      c.slice_ends.resize(std::max(c.slice_ends.size(), pc.slice_composited.size()));
      for (std::size_t k = 0; k < pc.slice_composited.size(); ++k) {
        c.slice_ends[k] = std::max(c.slice_ends[k], pc.slice_composited[k]);
      }
    }
    if (on_done) on_done(frame_, c);
    ++frame_;
    control_.set_done();
  }
}

}  // namespace erp::tlm_model
