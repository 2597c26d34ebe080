#pragma once
// One bank of a PE's compositing buffer: the ray columns of the current region's window this PE
// owns (a column is every row of one window column; ownership follows the column's voxel
// column, so whole columns move). Two banks per PE: a merge reads one and writes the other.

#include <memory>
#include <vector>

#include "tlm/pe_messages.h"

namespace erp::tlm_model {

class RayBank {
 public:
  // An empty bank for a window `columns` wide and `rows` high; front to back also keeps the
  // opacity in front of the region per ray.
  void reset(int columns, int rows, bool front_to_back) {
    columns_.clear();
    columns_.resize(static_cast<std::size_t>(columns));
    rows_ = rows, f2b_ = front_to_back, held_ = 0;
  }
  RayColumn* find(int kx) { return columns_[static_cast<std::size_t>(kx)].get(); }
  // A new empty column.
  RayColumn& create(int kx) {
    auto c = std::make_unique<RayColumn>();
    c->column = kx;
    c->rays.assign(static_cast<std::size_t>(rows_), {});
    if (f2b_) c->front.assign(static_cast<std::size_t>(rows_), 0);
    return put(std::move(c));
  }
  RayColumn& put(std::unique_ptr<RayColumn> c) {
    auto& slot = columns_[static_cast<std::size_t>(c->column)];
    if (slot) held_ -= rows_;
    slot = std::move(c);
    held_ += rows_;
    return *slot;
  }
  std::unique_ptr<RayColumn> take(int kx) {
    auto& slot = columns_[static_cast<std::size_t>(kx)];
    if (slot) held_ -= rows_;
    return std::move(slot);
  }
  int columns() const { return static_cast<int>(columns_.size()); }
  int rows() const { return rows_; }
  long long rays_held() const { return held_; }
  bool front_to_back() const { return f2b_; }

 private:
  std::vector<std::unique_ptr<RayColumn>> columns_;
  int rows_ = 0;
  bool f2b_ = false;
  long long held_ = 0;
};

}  // namespace erp::tlm_model
