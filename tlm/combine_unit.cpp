#include "tlm/combine_unit.h"

#include <vector>

#include "hls/combine_unit/combine_unit.h"
#include "tlm/dram.h"
#include "tlm/ray_words.h"

namespace erp::tlm_model {

CombineUnit::CombineUnit(sc_core::sc_module_name name, const DesignPoint& design)
    : sc_core::sc_module(name),
      dram("dram"),
      design_(design),
      period_(design.period_ns(), sc_core::SC_NS) {}

sc_time CombineUnit::combine(const FrameJob& job, sc_time ready, tlm_utils::tlm_quantumkeeper& qk,
                             sc_time& busy) {
  const hw::FrameRegisters& regs = *job.regs;
  const int bits = regs.formats.accum_bits, bytes = design_.ray_bytes();
  for (int i = static_cast<int>(regs.regions.size()) - 1; i >= 1; --i) {
    const hw::RegionRegisters &back = regs.regions[static_cast<std::size_t>(i)],
                              &front = regs.regions[static_cast<std::size_t>(i - 1)];
    const std::size_t behind_rays = static_cast<std::size_t>(back.x.count) * back.y.count;
    const std::size_t front_rays = static_cast<std::size_t>(front.x.count) * front.y.count;
    advance_to(qk, ready);
    std::vector<unsigned char> in((behind_rays + front_rays) * bytes);
    const sc_time read =
        gathered_transport(dram, tlm::TLM_READ_COMMAND,
                           {{job.part_base[static_cast<std::size_t>(i)],
                             static_cast<std::uint32_t>(behind_rays * bytes)},
                            {job.part_base[static_cast<std::size_t>(i - 1)],
                             static_cast<std::uint32_t>(front_rays * bytes)}},
                           in.data(), in.size(), qk.get_local_time(), "erp/combine");
    advance_to(qk, read);
    hls::stream<hw::Rgba16> behind, parts, combined;
    for (std::size_t k = 0; k < behind_rays; ++k) behind.write(unpack_ray(&in[k * bytes], bits));
    for (std::size_t k = 0; k < front_rays; ++k) {
      parts.write(unpack_ray(&in[(behind_rays + k) * bytes], bits));
    }
    // Transposed: the stream's rows are the windows' columns.
    hw::combine_unit(back.y.first, back.y.count, back.x.first, back.x.count, front.y.first,
                     front.y.count, front.x.first, front.x.count, back.shift_y, back.shift_x,
                     behind, parts, combined);
    std::vector<unsigned char> out(front_rays * bytes);
    for (std::size_t k = 0; k < front_rays; ++k) {
      pack_ray(combined.read(), bits, &out[k * bytes], bytes);
    }
    const long long walk =
        static_cast<long long>(hw::merge_walk_span(back.y.first, back.y.count, front.y.first,
                                                   front.y.count, back.shift_y)) *
        hw::merge_walk_span(back.x.first, back.x.count, front.x.first, front.x.count, back.shift_x);
    const sc_time walked =
        clock_of(qk) + (walk * design_.timing.ii + design_.timing.combine) * period_;
    busy += walked - clock_of(qk);
    advance_to(qk, walked);
    if (i > 1) {
      ready = gathered_transport(dram, tlm::TLM_WRITE_COMMAND,
                                 {{job.part_base[static_cast<std::size_t>(i - 1)],
                                   static_cast<std::uint32_t>(front_rays * bytes)}},
                                 out.data(), out.size(), qk.get_local_time(), "erp/combine");
      continue;
    }
    // The baseplane: the strip's own rows of each column.
    const FrameJob::BaseplaneOut& to = job.out;
    std::vector<Gather::Run> runs;
    std::vector<unsigned char> rows;
    for (int kx = 0; kx < front.x.count; ++kx) {
      const std::uint64_t at = to.address(kx, bytes);
      const auto length = static_cast<std::uint32_t>(to.rows * bytes);
      if (!runs.empty() && runs.back().address + runs.back().bytes == at) {
        runs.back().bytes += length;  // whole columns: one run
      } else {
        runs.push_back({at, length});
      }
      const std::size_t column = static_cast<std::size_t>(kx) * front.y.count + to.rows_from;
      rows.insert(rows.end(), out.begin() + static_cast<long>(column * bytes),
                  out.begin() + static_cast<long>((column + to.rows) * bytes));
    }
    ready = gathered_transport(dram, tlm::TLM_WRITE_COMMAND, std::move(runs), rows.data(),
                               rows.size(), qk.get_local_time(), "erp/combine");
  }
  return ready;
}

}  // namespace erp::tlm_model
