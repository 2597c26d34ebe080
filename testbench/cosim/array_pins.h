#pragma once
// The pins of one verilated pe_array (Vsc_pe_array_pN, P = N): a signal bound to every port, set
// and read through one interface whatever P made the packed ports' widths.

#include <memory>
#include <string>
#include <systemc>

#include "testbench/array_layout.h"
#include "testbench/cosim/axis_transactor.h"

namespace erp::cosim {

// The array's scalar registers, as the frame registers give them.
struct ArrayScalars {
  std::uint32_t nx = 0, ny = 0, slices = 0, regions = 0, termination_opacity = 0;
  bool descending = false, phong = false, front_to_back = false;
  std::int32_t light[3] = {0, 0, 0}, anisotropy[3] = {0, 0, 0};
  std::uint64_t fade_reciprocal = 0;
};

// One verilated array (testbench/CMakeLists.txt lists them): its P, each PE's column banks
// (columns, and rows a slot) and compositing buffer (rays a window, at most `max_window` along
// an axis).
struct ArrayModel {
  int pes = 0, max_columns = 0, max_rows = 0, max_rays = 0, max_window = 0;
  int memory_bits() const { return rtl::bank_memory_bits(max_rays, max_window); }
  int address_bits() const { return memory_bits() + 4; }  // pe_array.sv's RA
};
constexpr int kArrayMaxRegions = 16;
// The array verilated for `pes` PEs, or nullptr; and the Ps there are, as a phrase ("1, 2 or 4").
const ArrayModel* find_array_model(int pes);
std::string array_model_pes();

class ArrayPins {
 public:
  virtual ~ArrayPins() = default;
  virtual const ArrayModel& geometry() const = 0;
  int pes() const { return geometry().pes; }
  virtual void clock(bool level) = 0;
  virtual void reset_n(bool level) = 0;
  virtual void start(bool level) = 0;
  virtual bool done() const = 0;
  virtual bool idle() const = 0;
  virtual void scalars(const ArrayScalars& s) = 0;
  virtual void slices_allowed(std::uint32_t n) = 0;
  virtual void region_write(bool enable, int address, int field, std::uint64_t data) = 0;
  virtual void table_write(bool enable, bool reflectance, int address, std::uint64_t data) = 0;
  // The slice path: each slice's row window (its first row, bits 15:0, and its rows, 31:16) a
  // beat before its voxels, P voxels a beat, voxel p in bits 16 p.
  virtual void window(bool valid, std::uint32_t data) = 0;
  virtual bool window_ready() const = 0;
  virtual void slice(bool valid, const Words& data) = 0;
  virtual bool slice_ready() const = 0;
  // The buffer banks' host port (the array idle): PE p's address in bits p * address width; its
  // word comes out rtl::kBufferReadClocks clocks later.
  virtual void buffer(bool select, const Words& address) = 0;
  // Writes PE p's word (bits p * word width of `data`) where bit p of `pes` is set.
  virtual void buffer_write(std::uint32_t pes, const Words& data) = 0;
  virtual Words buffer_data() const = 0;
  // The fewest slices any PE has composited (read every clock: no allocation).
  virtual std::uint32_t least_slices_done() const = 0;
  virtual Words link_words() const = 0;
  virtual Words far_migrations() const = 0;
  // Verification: arms the forced link word (pe_array.sv); whether it has been taken.
  virtual void link_fault(bool armed) = 0;
  virtual bool link_fault_fired() const = 0;
  // The combine unit (front to back): ap_start naming the back part's region, its ap_done, and
  // its streams, a ray (pack_rgba) a beat.
  virtual void combine_start(bool level, int region) = 0;
  virtual bool combine_done() const = 0;
  virtual void combine_in(bool behind_valid, const Words& behind, bool front_valid,
                          const Words& front) = 0;
  virtual bool behind_ready() const = 0;
  virtual bool front_ready() const = 0;
  virtual void combined_ready(bool ready) = 0;
  virtual bool combined_valid() const = 0;
  virtual Words combined() const = 0;
  virtual void trace(sc_core::sc_trace_file* f) const = 0;
};

// The verilated array `model`, named `name`.
std::unique_ptr<ArrayPins> make_array_pins(const ArrayModel& model, const char* name);

}  // namespace erp::cosim
