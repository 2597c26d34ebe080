#pragma once
// What travels between PEs over the ring: a neighbour's voxel columns (for the gradient stencil
// and the bilinear footprint), its gradient plane, and ray columns (migrations, merge taps and
// front-to-back split taps).

#include <array>
#include <cstdint>
#include <vector>

#include "hls/shader/shader.h"

namespace erp::tlm_model {

using Gradient = std::array<std::int32_t, 3>;

// One column of compositing-buffer rays (window column `column`, every row of the window):
// the premultiplied RGBA part and, front to back, the opacity in front of the region.
struct RayColumn {
  int column = 0;
  std::vector<hw::Rgba16> rays;
  std::vector<std::uint32_t> front;
  bool empty() const;            // every ray and opacity zero
  bool carries_opacity() const;  // a ray's accumulated part has non-zero opacity
};

enum class MessageKind : int {
  kLeftColumns = 0,   // the sender's voxel columns, to its right neighbour (x - 1 there)
  kRightColumns = 1,  // ... to its left neighbour (x + 1 there)
  kGradients = 2,     // the sender's gradient plane, to its left neighbour
  kMigration = 3,     // ray columns whose owner changes between two slices
  kMergeTaps = 4,     // region columns a merge on another PE reads
  kSplitTaps = 5,     // opacity columns a front-to-back split on another PE reads
};
constexpr int kMessageKinds = 6;

struct Message {
  MessageKind kind = MessageKind::kMigration;
  int slice = 0;  // processing index the message belongs to
  std::vector<std::uint16_t> voxels;
  std::vector<Gradient> gradients;
  std::vector<RayColumn> columns;
};

// The mailbox key of a message: its slice and kind.
inline long long message_key(int slice, MessageKind kind) {
  return static_cast<long long>(slice) * kMessageKinds + static_cast<int>(kind);
}

}  // namespace erp::tlm_model
