#include "tlm/slice_fetcher.h"

namespace erp::tlm_model {

SliceFetcher::SliceFetcher(sc_core::sc_module_name name, const DesignPoint& design,
                           const VolumeLayout& layout, TimedFifo<SliceStream>& out)
    : sc_core::sc_module(name), dram("dram"), design_(design), layout_(layout), out_(out) {
  SC_THREAD(run);
}

void SliceFetcher::begin_frame(const hw::FrameRegisters* regs, const sc_time& start,
                               long long slice_base, std::vector<host::RowSpan> rows) {
  regs_ = regs;
  rows_ = std::move(rows);
  start_ = start;
  slice_base_ = slice_base;
  counters_ = {};
  slab_id_ = -1;
  go_.notify(sc_core::SC_ZERO_TIME);
}

void SliceFetcher::index_of(int x, int y, int z, int out[3]) const {
  const int r[3] = {x, y, z};
  for (int a = 0; a < 3; ++a) {
    const int axis = regs_->axis[a];
    out[axis] = regs_->flip[a] ? layout_.dims()[axis] - 1 - r[a] : r[a];
  }
}

bool SliceFetcher::brick_in_rows(const int brick[3], const host::RowSpan& rows) const {
  // The brick's extent along the volume axis render y maps to, in render rows.
  const int axis = regs_->axis[1], B = layout_.brick(), n = layout_.dims()[axis];
  int first = brick[axis] * B, last = std::min(n - 1, first + B - 1);
  if (regs_->flip[1]) first = n - 1 - first, last = n - 1 - last, std::swap(first, last);
  return last >= rows.first && first <= rows.last;
}

sc_time SliceFetcher::read(std::vector<Gather::Run> runs, std::uint64_t bytes,
                           std::vector<unsigned char>& data, tlm_utils::tlm_quantumkeeper& qk) {
  data.resize(bytes);
  return gathered_transport(dram, tlm::TLM_READ_COMMAND, std::move(runs), data.data(), bytes,
                            qk.get_local_time(), "erp/fetcher");
}

void SliceFetcher::run() {
  tlm_utils::tlm_quantumkeeper qk;
  const int vb = layout_.voxel_bytes();
  const sc_time latency(design_.dram.latency_ns, sc_core::SC_NS);
  std::vector<unsigned char> bytes;
  while (true) {
    sc_core::wait(go_);
    qk.reset();
    advance_to(qk, start_);
    const sc_time first_request = clock_of(qk);
    const int nx = regs_->dims[0], ny = regs_->dims[1], nz = regs_->dims[2];
    const bool b2f = !regs_->front_to_back;
    for (int k = 0; k < nz; ++k) {
      const int z = b2f ? nz - 1 - k : k;
      SliceStream s;
      s.seq = slice_base_ + k;
      s.index = k, s.z = z, s.nx = nx;
      const host::RowSpan rows = rows_.empty() ? host::RowSpan{0, ny - 1} : rows_[k];
      s.row0 = rows.empty() ? 0 : rows.first;
      s.ny = rows.count();
      s.voxels.resize(static_cast<std::size_t>(nx) * s.ny);
      // No slice buffer on the path: the read goes out when the distributor can stream the
      // slice, a first-word latency early (a few bursts of FIFO hide it).
      const sc_time ready = ready_for_->await(s.seq, qk);
      const sc_time issue = ready > clock_of(qk) + latency ? ready - latency : clock_of(qk);
      advance_to(qk, issue);
      Stamp stamp;
      int idx[3];
      if (layout_.layout() == DramLayout::kLinear) {
        std::vector<Gather::Run> runs;
        runs.reserve(static_cast<std::size_t>(s.ny));
        for (int y = s.row0; y < s.row0 + s.ny; ++y) {
          for (int x = 0; x < nx; ++x) {
            index_of(x, y, z, idx);
            const std::uint64_t a = layout_.address(idx[0], idx[1], idx[2]);
            if (!runs.empty() && runs.back().address + runs.back().bytes == a) {
              runs.back().bytes += vb;
            } else {
              runs.push_back({a, static_cast<std::uint32_t>(vb)});
            }
          }
        }
        const sc_time done = read(std::move(runs), s.voxels.size() * vb, bytes, qk);
        for (std::size_t i = 0; i < s.voxels.size(); ++i) {
          s.voxels[i] = vb == 1
                            ? bytes[i]
                            : static_cast<std::uint16_t>(bytes[2 * i] | (bytes[2 * i + 1] << 8));
        }
        stamp = {issue + latency, done};
      } else {
        const int B = layout_.brick();
        const int major = regs_->axis[2];
        index_of(0, 0, z, idx);
        const int slab = idx[major] / B;
        // A new slab: a strip reads the bricks under the rows its slices of the slab reach.
        host::RowSpan slab_rows{0, ny - 1};
        if (slab != slab_id_ && !rows_.empty()) {
          slab_rows = {};
          for (int j = 0; j < nz; ++j) {
            index_of(0, 0, b2f ? nz - 1 - j : j, idx);
            if (idx[major] / B == slab) slab_rows = host::hull(slab_rows, rows_[j]);
          }
        }
        if (slab != slab_id_ && !slab_rows.empty()) {
          // The slab buffer is free once its last slice has gone on (the slot just waited for).
          const auto& nb = layout_.bricks();
          std::vector<Gather::Run> runs;
          slab_offset_.assign(static_cast<std::size_t>(nb[0]) * nb[1] * nb[2], -1);
          const std::uint64_t brick_bytes = layout_.brick_voxels() * vb;
          long long offset = 0;
          for (int bk = 0; bk < nb[2]; ++bk) {
            for (int bj = 0; bj < nb[1]; ++bj) {
              for (int bi = 0; bi < nb[0]; ++bi) {
                const int b[3] = {bi, bj, bk};
                if (b[major] != slab || !brick_in_rows(b, slab_rows)) continue;
                const std::uint64_t id = layout_.brick_index(bi, bj, bk);
                runs.push_back({id * brick_bytes, static_cast<std::uint32_t>(brick_bytes)});
                slab_offset_[id] = offset;
                offset += static_cast<long long>(brick_bytes);
              }
            }
          }
          const sc_time done = read(std::move(runs), static_cast<std::uint64_t>(offset), slab_, qk);
          advance_to(qk, done);
          slab_id_ = slab;
          ++counters_.slabs;
          counters_.slab_high_water_bits =
              std::max(counters_.slab_high_water_bits, offset / vb * design_.voxel_bits());
        }
        for (int y = s.row0; y < s.row0 + s.ny; ++y) {
          for (int x = 0; x < nx; ++x) {
            index_of(x, y, z, idx);
            const std::uint64_t id = layout_.brick_index(idx[0] / B, idx[1] / B, idx[2] / B);
            const std::uint64_t inside =
                (static_cast<std::uint64_t>(idx[2] % B) * B + idx[1] % B) * B + idx[0] % B;
            const unsigned char* v = &slab_[slab_offset_[id] + inside * vb];
            s.voxels[static_cast<std::size_t>(y - s.row0) * nx + x] =
                vb == 1 ? v[0] : static_cast<std::uint16_t>(v[0] | (v[1] << 8));
          }
        }
        stamp = {clock_of(qk), clock_of(qk)};
      }
      counters_.voxels += static_cast<long long>(s.voxels.size());
      ++counters_.slices;
      out_.put(std::move(s), stamp, qk);
    }
    counters_.busy = clock_of(qk) - first_request;
    qk.sync();
  }
}

}  // namespace erp::tlm_model
