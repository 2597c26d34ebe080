#pragma once
// The control/status register map the host driver writes once per frame: the frame registers
// as 32-bit words, then the shader tables in their own window. The pipeline decodes the same
// words, so what the hardware steps with is exactly what crossed the bus.

#include <cstdint>
#include <memory>
#include <vector>

#include "hls/golden/golden.h"

namespace erp::tlm_model {

// What the control block loads into the PE array before a frame starts, a word a clock over
// the array's register ports: the shader tables, then each region's registers in the issuer's
// field order (ray_issuer.sv): slices, window columns and rows, the x and y steppers' four
// fields each, the window's first column and row, the shifts.
constexpr int kRegionFields = 15;

// Byte addresses in the control block.
constexpr std::uint64_t kRegStart = 0x0000;     // write 1: start the frame
constexpr std::uint64_t kRegStatus = 0x0004;    // reads 1 while busy, 2 when done
constexpr std::uint64_t kRegSections = 0x0008;  // strips in the frame (1: unsectioned)
constexpr std::uint64_t kRegFrame = 0x0100;     // each strip's image, see encode_section()
constexpr std::uint64_t kRegTables = 0x100000;  // RGBA table, then reflectance table
constexpr std::uint64_t kControlSize = 0x200000;

std::vector<std::uint32_t> encode_frame(const hw::FrameRegisters& regs);

// A strip of the frame as the array runs it: its registers, and where its rows of the baseplane
// go (its window-local rows `rows_from`, `rows` of them, to rows `rows_to` of a baseplane
// `window_rows` high at `baseplane`, column by column).
struct SectionImage {
  std::uint64_t baseplane = 0;
  int rows_from = 0, rows_to = 0, rows = 0, window_rows = 0;
  hw::FrameRegisters regs;
};
// Strip s's image lies at kRegFrame + s * kSectionStride.
constexpr std::uint64_t kSectionStride = 0x4000;
constexpr int kMaxSections = 64;
std::vector<std::uint32_t> encode_section(const SectionImage& section);
SectionImage decode_section(const std::vector<std::uint32_t>& words);
// Throws std::runtime_error on a malformed image (a driver bug, not user input).
hw::FrameRegisters decode_frame(const std::vector<std::uint32_t>& words);

// Tables as 32-bit words: per RGBA entry two words (r | g << 16, b | a << 16), then per
// reflectance entry one word (shade | highlight << 16).
std::vector<std::uint32_t> encode_tables(const hw::ShaderTables& tables, const hw::Formats& f);
// The entries an image loads into each table.
struct TableEntries {
  long long rgba = 0, reflectance = 0;
};
TableEntries decode_tables(const std::vector<std::uint32_t>& words, const hw::Formats& f,
                           hw::ShaderTables& tables);

}  // namespace erp::tlm_model
