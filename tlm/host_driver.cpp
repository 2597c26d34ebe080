#include "tlm/host_driver.h"

#include "tlm/register_map.h"

namespace erp::tlm_model {

HostDriver::HostDriver(sc_core::sc_module_name name, const hw::VoxelMemory& volume,
                       std::vector<std::uint32_t> frame_words,
                       std::vector<std::uint32_t> table_words, std::size_t baseplane_rays,
                       ControlBlock& block)
    : sc_core::sc_module(name),
      memory("memory"),
      control("control"),
      baseplane("baseplane"),
      volume_(volume),
      frame_words_(std::move(frame_words)),
      table_words_(std::move(table_words)),
      baseplane_words_(baseplane_rays),
      block_(block) {
  SC_THREAD(run);
}

void HostDriver::transfer(tlm_utils::simple_initiator_socket<HostDriver>& socket,
                          tlm::tlm_command command, std::uint64_t address, void* data,
                          std::size_t bytes, sc_core::sc_time& delay) {
  tlm::tlm_generic_payload trans;
  trans.set_command(command);
  trans.set_address(address);
  trans.set_data_ptr(static_cast<unsigned char*>(data));
  trans.set_data_length(static_cast<unsigned>(bytes));
  trans.set_streaming_width(static_cast<unsigned>(bytes));
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  socket->b_transport(trans, delay);
  if (trans.is_response_error()) SC_REPORT_FATAL("erp/host", trans.get_response_string().c_str());
}

void HostDriver::run() {
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  // Volume upload, a slice per transaction (before the frame: not part of its time).
  const std::size_t slice_words = static_cast<std::size_t>(volume_.dims[0]) * volume_.dims[1];
  for (int z = 0; z < volume_.dims[2]; ++z) {
    transfer(memory, tlm::TLM_WRITE_COMMAND, z * slice_words * 2,
             const_cast<std::uint16_t*>(volume_.slice(z)), slice_words * 2, delay);
  }
  transfer(control, tlm::TLM_WRITE_COMMAND, kRegFrame, frame_words_.data(), frame_words_.size() * 4,
           delay);
  transfer(control, tlm::TLM_WRITE_COMMAND, kRegTables, table_words_.data(),
           table_words_.size() * 4, delay);
  wait(delay);
  delay = sc_core::SC_ZERO_TIME;
  std::uint32_t go = 1;
  transfer(control, tlm::TLM_WRITE_COMMAND, kRegStart, &go, 4, delay);
  wait(block_.done);
  std::uint32_t status = 0;
  transfer(control, tlm::TLM_READ_COMMAND, kRegStatus, &status, 4, delay);
  if (status != 2) SC_REPORT_FATAL("erp/host", "pipeline did not report DONE");
  transfer(baseplane, tlm::TLM_READ_COMMAND, 0, baseplane_words_.data(),
           baseplane_words_.size() * sizeof(hw::Rgba16), delay);
  wait(delay);
  sc_core::sc_stop();
}

}  // namespace erp::tlm_model
