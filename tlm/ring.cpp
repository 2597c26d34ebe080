#include "tlm/ring.h"

#include <algorithm>
#include <cstdlib>

namespace erp::tlm_model {

bool RayColumn::empty() const {
  for (const hw::Rgba16& r : rays) {
    if (r.r || r.g || r.b || r.a) return false;
  }
  for (std::uint32_t f : front) {
    if (f) return false;
  }
  return true;
}

bool RayColumn::carries_opacity() const {
  return std::any_of(rays.begin(), rays.end(), [](const hw::Rgba16& r) { return r.a != 0; });
}

Ring::Ring(sc_core::sc_module_name name, const DesignPoint& design, Deliver deliver)
    : sc_core::sc_module(name),
      design_(design),
      deliver_(std::move(deliver)),
      P_(design.pes),
      right_(design.pes),
      left_(design.pes),
      right_schedule_(design.pes),
      left_schedule_(design.pes),
      right_busy_(design.pes),
      left_busy_(design.pes) {}

int Ring::channel_of(MessageKind kind) {
  switch (kind) {
    case MessageKind::kLeftColumns:
    case MessageKind::kRightColumns:
      return 0;
    case MessageKind::kGradients:
      return 1;
    default:
      return 2;
  }
}

int Ring::steps_between(int from, int to) const {
  int steps = ((to - from) % P_ + P_) % P_;
  if (steps > P_ / 2) steps -= P_;
  if (P_ % 2 == 0 && steps == -P_ / 2) steps = P_ / 2;
  return steps;
}

long long Ring::bits_of(const Message& m) const {
  long long rays = 0, fronts = 0;
  for (const RayColumn& c : m.columns) {
    rays += static_cast<long long>(c.rays.size());
    fronts += static_cast<long long>(c.front.size());
  }
  return static_cast<long long>(m.voxels.size()) * design_.voxel_bits() +
         static_cast<long long>(m.gradients.size()) * 3 * design_.gradient_bits() +
         rays * design_.ray_bits() + fronts * design_.opacity_bits();
}

void Ring::send(int from, int steps, Message message, Stamp sent) {
  const int to = ((from + steps) % P_ + P_) % P_;
  const long long key = message_key(message.slice, message.kind);
  if (steps == 0 || P_ == 1) {
    deliver_(to, key, from, std::move(message), sent);
    return;
  }
  if (fault_slice_ >= 0 && !fault_fired_ && message.kind == MessageKind::kMigration &&
      message.slice >= fault_slice_) {
    for (RayColumn& c : message.columns) {
      for (hw::Rgba16& r : c.rays) {
        if (r.a == 0 || fault_fired_) continue;
        r.r ^= 1u << (design_.formats.accum_bits - 2);
        fault_fired_ = true;
      }
    }
  }
  long long words = static_cast<long long>(message.voxels.size() + message.gradients.size());
  for (const RayColumn& c : message.columns) {
    words += static_cast<long long>(std::max(c.rays.size(), c.front.size()));
  }
  const long long bits = bits_of(message);
  const sc_time period(design_.period_ns(), sc_core::SC_NS);
  const int channel = channel_of(message.kind);
  // The ray channel carries whole rays (front to back each with its opacity in front): as many
  // a clock as fit the link side by side, or one over several clocks when it is wider than the
  // link. The voxel and gradient channels take a word a clock.
  long long clocks = words;
  if (channel == 2) {
    long long rays = 0, rays_with_front = 0;
    for (const RayColumn& c : message.columns) {
      (c.front.empty() ? rays : rays_with_front) +=
          static_cast<long long>(std::max(c.rays.size(), c.front.size()));
    }
    auto clocks_for = [&](long long n, long long word_bits) {
      const long long link = design_.link_bits;
      if (word_bits <= link) return (n + link / word_bits - 1) / (link / word_bits);
      return n * ((word_bits + link - 1) / link);
    };
    clocks = clocks_for(rays, design_.ray_bits()) +
             clocks_for(rays_with_front, design_.ray_bits() + design_.opacity_bits());
  }
  const sc_time duration = clocks * period;
  const sc_time latency = design_.link_latency * period;
  Stamp at = sent;
  int p = from;
  const int dir = steps > 0 ? 1 : -1;
  for (int hop = 0; hop < std::abs(steps); ++hop) {
    const int link = dir > 0 ? p : (p - 1 + P_) % P_;
    LinkCounters& c = dir > 0 ? right_[link] : left_[link];
    LinkSchedule& schedule = (dir > 0 ? right_schedule_[link] : left_schedule_[link])[channel];
    sc_time& busy = (dir > 0 ? right_busy_[link] : left_busy_[link])[channel];
    const LinkSchedule::Span span = schedule.reserve(at.first, clocks, period);
    busy += duration;
    c.words += words, c.bits += bits, c.busy = std::max(c.busy, busy);
    c.kind_words[static_cast<std::size_t>(message.kind)] += words;
    at = {span.first + latency, std::max(at.last, span.last) + latency};
    p = (p + dir + P_) % P_;
  }
  max_hop_ = std::max(max_hop_, std::abs(steps));
  deliver_(to, key, from, std::move(message), at);
}

std::vector<LinkCounters> Ring::links() const {
  std::vector<LinkCounters> out(P_ > 1 ? P_ : 0);
  for (std::size_t l = 0; l < out.size(); ++l) {
    out[l].words = right_[l].words + left_[l].words;
    out[l].bits = right_[l].bits + left_[l].bits;
    for (int k = 0; k < kMessageKinds; ++k) {
      out[l].kind_words[k] = right_[l].kind_words[k] + left_[l].kind_words[k];
    }
    out[l].busy = std::max(right_[l].busy, left_[l].busy);
  }
  return out;
}

long long Ring::words() const {
  long long w = 0;
  for (const LinkCounters& c : links()) w += c.words;
  return w;
}

void Ring::reset_counters() {
  for (auto& c : right_) c = {};
  for (auto& c : left_) c = {};
  for (auto& b : right_busy_) b = {};
  for (auto& b : left_busy_) b = {};
  for (auto& channels : right_schedule_)
    for (LinkSchedule& s : channels) s.clear();
  for (auto& channels : left_schedule_)
    for (LinkSchedule& s : channels) s.clear();
  max_hop_ = 0;
  fault_fired_ = false;
}

}  // namespace erp::tlm_model
