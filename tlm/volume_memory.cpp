#include "tlm/volume_memory.h"

#include <cstring>

namespace erp::tlm_model {

VolumeMemory::VolumeMemory(sc_core::sc_module_name name, std::size_t bytes, const DramModel& dram)
    : sc_core::sc_module(name),
      socket("socket"),
      upload("upload"),
      storage_(bytes, 0),
      dram_(dram) {
  socket.register_b_transport(this, &VolumeMemory::b_transport);
  socket.register_get_direct_mem_ptr(this, &VolumeMemory::get_direct_mem_ptr);
  upload.register_b_transport(this, &VolumeMemory::b_transport);
}

void VolumeMemory::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const std::uint64_t address = trans.get_address();
  const unsigned length = trans.get_data_length();
  if (address + length > storage_.size() || trans.get_byte_enable_ptr() != nullptr) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (trans.is_read()) {
    std::memcpy(trans.get_data_ptr(), &storage_[address], length);
    bytes_read_ += length;
    ++reads_;
  } else if (trans.is_write()) {
    std::memcpy(&storage_[address], trans.get_data_ptr(), length);
    bytes_written_ += length;
    ++writes_;
  } else {
    trans.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  delay += dram_.transfer_time(length);
  trans.set_dmi_allowed(true);
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

bool VolumeMemory::get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  dmi.allow_read_write();
  dmi.set_dmi_ptr(storage_.data());
  dmi.set_start_address(0);
  dmi.set_end_address(storage_.size() - 1);
  dmi.set_read_latency(dram_.transfer_time(dram_.burst_bytes));
  dmi.set_write_latency(dram_.transfer_time(dram_.burst_bytes));
  return true;
}

}  // namespace erp::tlm_model
