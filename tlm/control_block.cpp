#include "tlm/control_block.h"

#include <algorithm>
#include <cstring>

namespace erp::tlm_model {

ControlBlock::ControlBlock(sc_core::sc_module_name name)
    : sc_core::sc_module(name), socket("socket") {
  socket.register_b_transport(this, &ControlBlock::b_transport);
}

std::vector<std::uint32_t> ControlBlock::section_words(int s) const {
  const std::size_t first = static_cast<std::size_t>(s) * kSectionStride / 4;
  const std::size_t last = std::min(frame_.size(), first + kSectionStride / 4);
  if (first >= last) return {};
  return std::vector<std::uint32_t>(frame_.begin() + static_cast<long>(first),
                                    frame_.begin() + static_cast<long>(last));
}

void ControlBlock::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const std::uint64_t address = trans.get_address();
  const unsigned length = trans.get_data_length();
  unsigned char* data = trans.get_data_ptr();
  if (length % 4 != 0 || address % 4 != 0 || address + length > kControlSize) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  auto window = [&](std::vector<std::uint32_t>& words, std::uint64_t base) {
    const std::size_t first = (address - base) / 4, count = length / 4;
    if (words.size() < first + count) words.resize(first + count);
    if (trans.is_write()) {
      std::memcpy(&words[first], data, length);
    } else {
      std::memcpy(data, &words[first], length);
    }
  };
  if (address >= kRegTables) {
    window(tables_, kRegTables);
  } else if (address >= kRegFrame) {
    window(frame_, kRegFrame);
  } else if (address == kRegStart && length == 4 && trans.is_write()) {
    std::uint32_t value;
    std::memcpy(&value, data, 4);
    if (value == 1) {
      status_ = 1;
      start.notify(delay);
    }
  } else if (address == kRegSections && length == 4 && trans.is_write()) {
    std::memcpy(&sections_, data, 4);
  } else if (address == kRegStatus && length == 4 && trans.is_read()) {
    std::memcpy(data, &status_, 4);
  } else {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (trans.is_write()) bytes_written_ += length;
  delay += sc_core::sc_time(10 * (length / 4), sc_core::SC_NS);  // a register bus, ~100 MHz
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace erp::tlm_model
