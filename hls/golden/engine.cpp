#include "engine.h"

#include <algorithm>

#include "merge_rows.h"

namespace erp::hw {
namespace {

std::size_t window_size(const RegionRegisters& r) {
  return static_cast<std::size_t>(r.x.count) * r.y.count;
}

}  // namespace

FrameEngine::FrameEngine(const FrameRegisters& regs, const ShaderTables& tables,
                         const VoxelMemory& volume)
    : regs_(regs),
      tables_(tables),
      volume_(volume),
      alpha_runs_(alpha_runs(tables.rgba, 1 << regs.formats.voxel_bits)) {
  if (regs_.front_to_back) parts_.resize(regs_.regions.size());
}

int FrameEngine::slice_count(int region) const {
  const RegionRegisters& r = regs_.regions[region];
  return r.slice_last >= r.slice_first ? r.slice_last - r.slice_first + 1 : 0;
}

int FrameEngine::slice_at(int region, int n) const {
  const RegionRegisters& r = regs_.regions[region];
  return regs_.front_to_back ? r.slice_first + n : r.slice_last - n;
}

void FrameEngine::for_rows(int rows, const std::function<void(int, int)>& body) const {
  if (run_rows_ && !record_) {
    run_rows_(rows, body);
  } else {
    body(0, rows);
  }
}

void FrameEngine::merge(const Rgba16* src, const RegionRegisters& back, Rgba16* dst,
                        const RegionRegisters& front, std::vector<MergeWindow>* recorded) {
  if (merge_) {
    std::vector<MergeWindow> windows;
    merge_windows(src, back.x, back.y, back.shift_x, back.shift_y, front.x, front.y, windows);
    merge_(windows, dst);
    return;
  }
  if (recorded) {
    bartlett_merge(src, back.x, back.y, back.shift_x, back.shift_y, dst, front.x, front.y,
                   regs_.formats, recorded);
    return;
  }
  for_rows(front.y.count, [&](int begin, int end) {
    bartlett_merge_rows_separable(src, back.x, back.y, back.shift_x, back.shift_y, dst, front.x,
                                  front.y, begin, end, regs_.formats);
  });
}

void FrameEngine::begin_region(int region) {
  const RegionRegisters& r = regs_.regions[region];
  const Formats& f = regs_.formats;
  const std::size_t n = window_size(r), row = static_cast<std::size_t>(r.x.count);
  resampled_rays_ = 0;
  auto clear = [&](RayWindow& window) {
    window.resize(n);
    for_rows(r.y.count, [&](int begin, int end) {
      std::fill(window.begin() + begin * row, window.begin() + end * row, Rgba16{});
    });
  };
  if (!regs_.front_to_back) {
    // The two windows of a boundary take turns in two allocations, which keep their pages
    // (windows shrink towards the front); the merge writes every ray of the new one.
    RayWindow next = std::move(spare_);
    if (current_ >= 0) {
      next.resize(n);
      const RegionRegisters& back = regs_.regions[current_];
      merge(buffer_.data(), back, next.data(), r, record_ ? &record_->merge_in : nullptr);
      if (record_) record_->merge_out.insert(record_->merge_out.end(), next.begin(), next.end());
      resampled_rays_ = static_cast<long long>(next.size());
    } else {
      clear(next);
    }
    spare_ = std::move(buffer_);
    buffer_ = std::move(next);
  } else {
    if (current_ >= 0) {
      // The opacity in front over the old window, taken before the vector takes the new
      // window's size: a smaller new window would otherwise cut off the old one's last rows.
      const RegionRegisters& front = regs_.regions[current_];
      LargeVector<Rgba16> opacity(in_front_.size());
      for (std::size_t k = 0; k < opacity.size(); ++k) opacity[k].a = in_front_[k];
      in_front_.resize(n);
      RayWindow split(n);
      for_rows(r.y.count, [&](int begin, int end) {
        bilinear_split_rows(opacity.data(), front.x, front.y, r.shift_x, r.shift_y, split.data(),
                            r.x, r.y, begin, end, f);
        for (std::size_t k = begin * row; k < end * row; ++k) in_front_[k] = split[k].a;
      });
      resampled_rays_ = static_cast<long long>(split.size());
    } else {
      in_front_.assign(n, 0u);
    }
    clear(buffer_);
  }
  current_ = region;
}

long long FrameEngine::composite(const SliceWork& work, int row_begin, int row_end) {
  return composite_rows(regs_, tables_, regs_.regions[current_], volume_, work, row_begin, row_end,
                        buffer_.data(), regs_.front_to_back ? in_front_.data() : nullptr,
                        alpha_runs_, record_);
}

void FrameEngine::end_region() {
  if (!regs_.front_to_back) return;
  const RegionRegisters& r = regs_.regions[current_];
  const std::size_t row = static_cast<std::size_t>(r.x.count);
  for_rows(r.y.count, [&](int begin, int end) {
    for (std::size_t k = begin * row; k < end * row; ++k) {
      in_front_[k] = opacity_through(in_front_[k], buffer_[k].a, regs_.formats);
    }
  });
  parts_[current_] = std::move(buffer_);
  buffer_.clear();
}

RayWindow FrameEngine::finish() {
  if (!regs_.front_to_back) return std::move(buffer_);
  // Each region over the Bartlett merge of the regions behind it, from the back.
  const Formats& f = regs_.formats;
  for (int i = regions() - 1; i >= 1; --i) {
    const RegionRegisters &back = regs_.regions[i], &front = regs_.regions[i - 1];
    RayWindow behind(window_size(front));
    merge(parts_[i].data(), back, behind.data(), front, nullptr);
    Rgba16* part = parts_[i - 1].data();
    for_rows(front.y.count, [&](int begin, int end) {
      const std::size_t row = static_cast<std::size_t>(front.x.count);
      for (std::size_t k = begin * row; k < end * row; ++k) {
        part[k] = composite_b2f(behind[k], part[k], f);
      }
    });
  }
  return std::move(parts_[0]);
}

}  // namespace erp::hw
