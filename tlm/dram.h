#pragma once
// DRAM as a TLM-2.0 target: the uploaded volume, the front-to-back region parts and the
// baseplane. A transaction moves a list of byte runs (a Gather extension; without one, the
// payload's own address range): whole bursts move, so a run shorter than a burst over-fetches
// the rest of it. The channels are one resource: a transaction waits for the ones before it,
// then takes the first-word latency and its bursts at the sustained bandwidth.

#include <tlm_utils/multi_passthrough_target_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>
#include <utility>
#include <vector>

#include "tlm/design_point.h"

namespace erp::tlm_model {

// Byte runs a transaction reads or writes, concatenated in the data pointer.
struct Gather : tlm::tlm_extension<Gather> {
  struct Run {
    std::uint64_t address;
    std::uint32_t bytes;
  };
  std::vector<Run> runs;
  tlm::tlm_extension_base* clone() const override { return new Gather(*this); }
  void copy_from(const tlm::tlm_extension_base& other) override {
    runs = static_cast<const Gather&>(other).runs;
  }
};

// One gathered transaction through an initiator's DRAM socket: `runs`, their bytes
// concatenated at `data`, issued at the quantum keeper's local time. Returns the time it
// completes; a failed response is fatal, reported under `who`.
template <typename Socket>
sc_core::sc_time gathered_transport(Socket& dram, tlm::tlm_command command,
                                    std::vector<Gather::Run> runs, unsigned char* data,
                                    std::uint64_t bytes, const sc_core::sc_time& local_time,
                                    const char* who) {
  Gather gather;
  gather.runs = std::move(runs);
  tlm::tlm_generic_payload trans;
  trans.set_command(command);
  trans.set_address(gather.runs.empty() ? 0 : gather.runs.front().address);
  trans.set_data_ptr(data);
  trans.set_data_length(static_cast<unsigned>(bytes));
  trans.set_streaming_width(static_cast<unsigned>(bytes));
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  trans.set_extension(&gather);
  sc_core::sc_time delay = local_time;
  dram->b_transport(trans, delay);
  trans.clear_extension(&gather);
  if (trans.is_response_error()) SC_REPORT_FATAL(who, "DRAM transaction failed");
  return sc_core::sc_time_stamp() + delay;
}

struct DramCounters {
  long long read_bytes = 0, write_bytes = 0;    // moved: whole bursts
  long long needed_read = 0, needed_write = 0;  // what the runs asked for
  long long read_bursts = 0, write_bursts = 0, transactions = 0;
  double busy_ns = 0;  // channel time spent
};

class Dram : public sc_core::sc_module {
 public:
  // The fetcher, every PE (baseplane, parts) and the host bind here.
  tlm_utils::multi_passthrough_target_socket<Dram> socket;

  Dram(sc_core::sc_module_name name, std::uint64_t bytes, const DramTiming& timing);

  const DramCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }
  std::uint64_t size() const { return storage_.size(); }
  // Bursts touched by runs (each counted once), for a what-if without moving data.
  long long bursts_of(const std::vector<Gather::Run>& runs);

 private:
  void b_transport(int initiator, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);

  std::vector<unsigned char> storage_;
  DramTiming timing_;
  sc_core::sc_time busy_until_;
  std::vector<std::uint64_t> touched_bits_;  // a bit per burst, cleared after each count
  std::vector<std::uint64_t> touched_;
  DramCounters counters_;
};

}  // namespace erp::tlm_model
