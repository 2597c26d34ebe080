#include "tlm/dram.h"

#include <algorithm>
#include <cstring>

namespace erp::tlm_model {

Dram::Dram(sc_core::sc_module_name name, std::uint64_t bytes, const DramTiming& timing)
    : sc_core::sc_module(name),
      socket("socket"),
      storage_(bytes, 0),
      timing_(timing),
      touched_bits_((bytes / timing.burst_bytes + 64) / 64 + 1, 0) {
  socket.register_b_transport(this, &Dram::b_transport);
}

long long Dram::bursts_of(const std::vector<Gather::Run>& runs) {
  const std::uint64_t burst = static_cast<std::uint64_t>(timing_.burst_bytes);
  long long count = 0;
  for (const Gather::Run& r : runs) {
    if (r.bytes == 0) continue;
    for (std::uint64_t b = r.address / burst; b <= (r.address + r.bytes - 1) / burst; ++b) {
      std::uint64_t& word = touched_bits_[b / 64];
      const std::uint64_t bit = std::uint64_t{1} << (b % 64);
      if (word & bit) continue;
      word |= bit;
      touched_.push_back(b);
      ++count;
    }
  }
  for (std::uint64_t b : touched_) touched_bits_[b / 64] = 0;
  touched_.clear();
  return count;
}

void Dram::b_transport(int, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  Gather* gather = nullptr;
  trans.get_extension(gather);
  std::vector<Gather::Run> own;
  if (!gather) own.push_back({trans.get_address(), trans.get_data_length()});
  const std::vector<Gather::Run>& runs = gather ? gather->runs : own;
  std::uint64_t total = 0;
  for (const Gather::Run& r : runs) {
    if (r.address + r.bytes > storage_.size()) {
      trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
    total += r.bytes;
  }
  if (total != trans.get_data_length()) {
    trans.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    return;
  }
  unsigned char* data = trans.get_data_ptr();
  const bool write = trans.is_write();
  for (const Gather::Run& r : runs) {
    if (write) {
      std::memcpy(&storage_[r.address], data, r.bytes);
    } else {
      std::memcpy(data, &storage_[r.address], r.bytes);
    }
    data += r.bytes;
  }
  const long long bursts = bursts_of(runs);
  const long long moved = bursts * timing_.burst_bytes;
  ++counters_.transactions;
  if (write) {
    counters_.write_bytes += moved, counters_.needed_write += static_cast<long long>(total);
    counters_.write_bursts += bursts;
  } else {
    counters_.read_bytes += moved, counters_.needed_read += static_cast<long long>(total);
    counters_.read_bursts += bursts;
  }
  // Queue behind the channel's earlier work, then latency and bursts.
  const sc_core::sc_time issue = sc_core::sc_time_stamp() + delay;
  const sc_core::sc_time start = std::max(issue, busy_until_);
  const double transfer_ns = static_cast<double>(moved) / timing_.bytes_per_second() * 1e9;
  busy_until_ = start + sc_core::sc_time(transfer_ns, sc_core::SC_NS);
  counters_.busy_ns += transfer_ns;
  const sc_core::sc_time done = busy_until_ + sc_core::sc_time(timing_.latency_ns, sc_core::SC_NS);
  delay = done - sc_core::sc_time_stamp();
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace erp::tlm_model
