#pragma once
// The ring of nearest-neighbour links (rule 1): link p joins PE p and PE p+1 (mod P). Each way
// a link is three channels, as the RTL's link ports are: neighbour voxels a voxel a clock,
// gradient planes a gradient a clock, and ray columns (migrations and resampler taps)
// as many whole rays (front to back each with its opacity in front) a clock as fit link_bits,
// a ray over several clocks if it is wider. A message to a PE further away goes hop by hop, each
// hop occupying its channel for the message's length (in the clocks other messages leave free,
// link_schedule.h) and counted in its link's words and cycles. A message to the sender itself (P =
// 1, or a tap a PE already holds) is a local copy.

#include <array>
#include <functional>
#include <systemc>
#include <vector>

#include "tlm/design_point.h"
#include "tlm/link_schedule.h"
#include "tlm/pe_messages.h"
#include "tlm/timed_channel.h"

namespace erp::tlm_model {

struct LinkCounters {
  long long words = 0, bits = 0;
  std::array<long long, kMessageKinds> kind_words{};  // words by MessageKind
  sc_time busy;
};

class Ring : public sc_core::sc_module {
 public:
  using Deliver = std::function<void(int to, long long key, int from, Message&&, Stamp)>;

  // The links are called into by the PEs' processes (an interface-method call on a channel);
  // `deliver` puts what arrives into the destination PE's mailbox.
  Ring(sc_core::sc_module_name name, const DesignPoint& design, Deliver deliver);

  // Sends `message` from PE `from` `steps` hops round the ring (positive: towards higher PE
  // numbers). `sent` is when its first and last word leave the sender. Words: voxels,
  // gradients or rays; their bits come from the formats.
  void send(int from, int steps, Message message, Stamp sent);
  // The shorter way round from `from` to `to` (to the right on a tie).
  int steps_between(int from, int to) const;

  // Link fault: the first migrated ray with non-zero opacity in a message of slice `slice` or
  // later has one bit of its red channel flipped in transit.
  void arm_link_fault(int slice) { fault_slice_ = slice; }
  bool fault_fired() const { return fault_fired_; }

  // Per link, both directions together.
  std::vector<LinkCounters> links() const;
  long long words() const;
  int max_hop() const { return max_hop_; }
  long long non_neighbour_words() const { return 0; }  // nothing moves between PEs but here
  void reset_counters();
  long long bits_of(const Message& m) const;

 private:
  const DesignPoint& design_;
  Deliver deliver_;
  int P_;
  static constexpr int kChannels = 3;  // voxels, gradients, ray columns
  static int channel_of(MessageKind kind);
  std::vector<LinkCounters> right_, left_;  // link p, rightwards (p -> p+1) and leftwards
  // Per link and channel: its clocks reserved, and how long it has been busy this frame.
  std::vector<std::array<LinkSchedule, kChannels>> right_schedule_, left_schedule_;
  std::vector<std::array<sc_time, kChannels>> right_busy_, left_busy_;
  int max_hop_ = 0;
  int fault_slice_ = -1;
  bool fault_fired_ = false;
};

}  // namespace erp::tlm_model
