#pragma once
// The control/status register block: a TLM-2.0 target the host driver writes the frame
// registers and shader tables into, then START; the pipeline raises DONE.

#include <tlm_utils/simple_target_socket.h>

#include <systemc>
#include <tlm>
#include <vector>

#include "tlm/register_map.h"

namespace erp::tlm_model {

class ControlBlock : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<ControlBlock> socket;
  sc_core::sc_event start, done;

  explicit ControlBlock(sc_core::sc_module_name name);

  const std::vector<std::uint32_t>& frame_words() const { return frame_; }
  int sections() const { return static_cast<int>(sections_); }
  // Strip s's image words (see register_map.h).
  std::vector<std::uint32_t> section_words(int s) const;
  const std::vector<std::uint32_t>& table_words() const { return tables_; }
  void set_done() {
    status_ = 2;
    done.notify(sc_core::SC_ZERO_TIME);
  }
  long long bytes_written() const { return bytes_written_; }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);

  std::vector<std::uint32_t> frame_, tables_;
  std::uint32_t status_ = 0, sections_ = 1;
  long long bytes_written_ = 0;
};

}  // namespace erp::tlm_model
