#include "tlm/host_driver.h"

#include "tlm/ray_words.h"
#include "tlm/register_map.h"

namespace erp::tlm_model {

HostDriver::HostDriver(sc_core::sc_module_name name, const hw::VoxelMemory& volume,
                       const VolumeLayout& layout, std::vector<HostFrame> frames, int accum_bits,
                       int ray_bytes, ControlBlock& block)
    : sc_core::sc_module(name),
      dram("dram"),
      control("control"),
      volume_(volume),
      layout_(layout),
      frames_(std::move(frames)),
      accum_bits_(accum_bits),
      ray_bytes_(ray_bytes),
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
  // The upload, once: the layout's bytes (bricks padded with zeros), in 1 MiB writes.
  {
    std::vector<unsigned char> image(layout_.bytes(), 0);
    const int vb = layout_.voxel_bytes();
    const auto& d = layout_.dims();
    std::size_t i = 0;
    for (int k = 0; k < d[2]; ++k) {
      for (int j = 0; j < d[1]; ++j) {
        for (int x = 0; x < d[0]; ++x, ++i) {
          const std::uint64_t a = layout_.address(x, j, k);
          image[a] = static_cast<unsigned char>(volume_.words[i] & 0xff);
          if (vb > 1) image[a + 1] = static_cast<unsigned char>(volume_.words[i] >> 8);
        }
      }
    }
    constexpr std::size_t kChunk = 1 << 20;
    for (std::size_t at = 0; at < image.size(); at += kChunk) {
      const std::size_t n = std::min(kChunk, image.size() - at);
      transfer(dram, tlm::TLM_WRITE_COMMAND, at, &image[at], n, delay);
    }
    ++counters_.uploads;
    counters_.upload_bytes = static_cast<long long>(image.size());
  }
  for (HostFrame& f : frames_) {
    std::uint32_t sections = static_cast<std::uint32_t>(f.section_words.size());
    transfer(control, tlm::TLM_WRITE_COMMAND, kRegSections, &sections, 4, delay);
    for (std::size_t s = 0; s < f.section_words.size(); ++s) {
      transfer(control, tlm::TLM_WRITE_COMMAND, kRegFrame + s * kSectionStride,
               f.section_words[s].data(), f.section_words[s].size() * 4, delay);
    }
    transfer(control, tlm::TLM_WRITE_COMMAND, kRegTables, f.table_words.data(),
             f.table_words.size() * 4, delay);
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
    std::uint32_t go = 1;
    transfer(control, tlm::TLM_WRITE_COMMAND, kRegStart, &go, 4, delay);
    wait(block_.done);
    std::uint32_t status = 0;
    transfer(control, tlm::TLM_READ_COMMAND, kRegStatus, &status, 4, delay);
    if (status != 2) SC_REPORT_FATAL("erp/host", "the array did not report DONE");
    // The baseplane, column by column in DRAM, into rows.
    const std::size_t rays = static_cast<std::size_t>(f.columns) * f.rows;
    std::vector<unsigned char> bytes(rays * ray_bytes_);
    transfer(dram, tlm::TLM_READ_COMMAND, f.baseplane_address, bytes.data(), bytes.size(), delay);
    std::vector<hw::Rgba16> baseplane(rays);
    for (int kx = 0; kx < f.columns; ++kx) {
      for (int ky = 0; ky < f.rows; ++ky) {
        baseplane[static_cast<std::size_t>(ky) * f.columns + kx] = unpack_ray(
            &bytes[(static_cast<std::size_t>(kx) * f.rows + ky) * ray_bytes_], accum_bits_);
      }
    }
    baseplanes_.push_back(std::move(baseplane));
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
  }
  sc_core::sc_stop();
}

}  // namespace erp::tlm_model
