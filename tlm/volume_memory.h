#pragma once
// Volume memory (DRAM) as a TLM-2.0 target: the voxel words the host loads, read by the slice
// fetcher with b_transport (timed by the DRAM model) or through DMI (untimed, for tools).

#include <tlm_utils/simple_target_socket.h>

#include <systemc>
#include <tlm>
#include <vector>

#include "tlm/dram.h"

namespace erp::tlm_model {

class VolumeMemory : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<VolumeMemory> socket;  // the pipeline's slice fetcher
  tlm_utils::simple_target_socket<VolumeMemory> upload;  // the host loading the volume

  VolumeMemory(sc_core::sc_module_name name, std::size_t bytes, const DramModel& dram);

  long long bytes_read() const { return bytes_read_; }
  long long bytes_written() const { return bytes_written_; }
  long long read_transactions() const { return reads_; }
  long long write_transactions() const { return writes_; }
  std::size_t size() const { return storage_.size(); }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);

  std::vector<unsigned char> storage_;
  DramModel dram_;
  long long bytes_read_ = 0, bytes_written_ = 0, reads_ = 0, writes_ = 0;
};

}  // namespace erp::tlm_model
