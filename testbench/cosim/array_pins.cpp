#include "testbench/cosim/array_pins.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "array_models.h"
#include "hls/golden/golden.h"
#include "testbench/array_layout.h"
#include "testbench/cosim/rtl_array.h"

namespace erp::cosim {
namespace {

constexpr ArrayModel kModels[] = {
#define ERP_ARRAY_MODEL_ENTRY(P, COLUMNS, ROWS, RAYS, WINDOW) {P, COLUMNS, ROWS, RAYS, WINDOW},
    ERP_ARRAY_MODELS(ERP_ARRAY_MODEL_ENTRY)
#undef ERP_ARRAY_MODEL_ENTRY
};
constexpr int kWordBits = 5 * hw::kDefaultFormats.accum_bits;

// PE p's 32-bit count in a packed port.
template <typename T>
std::uint32_t count_of(const T& counts, int p) {
  if constexpr (std::is_integral_v<T>) {
    return static_cast<std::uint32_t>(std::uint64_t{counts} >> (32 * p));
  } else {
    return static_cast<std::uint32_t>(counts.get_word(p));
  }
}

// The array verilated for P with bank addresses of AddressBits (pe_array.sv's RA).
template <int P, int AddressBits, typename Model>
class PinsOf final : public ArrayPins {
 public:
  PinsOf(const char* name, const ArrayModel& geometry) : geometry_(geometry), model(name) {
    model.ap_clk(clk), model.ap_rst_n(rst_n), model.ap_start(start_), model.ap_done(done_);
    model.ap_idle(idle_), model.ap_ready(ready_);
    model.nx(nx), model.ny(ny), model.slices(slices), model.descending(descending);
    model.phong(phong), model.light_x(light[0]), model.light_y(light[1]);
    model.light_z(light[2]), model.anisotropy_x(anisotropy[0]);
    model.anisotropy_y(anisotropy[1]), model.anisotropy_z(anisotropy[2]);
    model.fade_reciprocal(fade_reciprocal), model.front_to_back(front_to_back);
    model.termination_opacity(termination_opacity), model.table_we(table_we);
    model.table_select(table_select), model.table_address(table_address);
    model.table_data(table_data), model.regions(regions), model.region_we(region_we);
    model.region_address(region_address), model.region_field(region_field);
    model.region_data(region_data), model.slices_allowed(allowed);
    model.window_TDATA(window_data), model.window_TVALID(window_valid);
    model.window_TREADY(window_ready_);
    model.slice_TDATA(slice_data), model.slice_TVALID(slice_valid);
    model.slice_TREADY(slice_ready_);
    model.buffer_select(buffer_select), model.buffer_we(buffer_we);
    model.buffer_address(buffer_address), model.buffer_wdata(buffer_wdata);
    model.buffer_rdata(buffer_rdata), model.slices_done(slices_done_);
    model.link_words(link_words_), model.far_migrations(far_migrations_);
    model.link_fault(link_fault_), model.link_fault_fired(link_fault_fired_);
    model.combine_start(combine_start_), model.combine_region(combine_region_);
    model.combine_done(combine_done_), model.combine_idle(combine_idle_);
    model.behind_TDATA(behind_data), model.behind_TVALID(behind_valid);
    model.behind_TREADY(behind_ready_), model.front_TDATA(front_data);
    model.front_TVALID(front_valid), model.front_TREADY(front_ready_);
    model.combined_TDATA(combined_data), model.combined_TVALID(combined_valid_);
    model.combined_TREADY(combined_ready_);
  }
  const ArrayModel& geometry() const override { return geometry_; }
  void clock(bool level) override { clk.write(level); }
  void reset_n(bool level) override { rst_n.write(level); }
  void start(bool level) override { start_.write(level); }
  bool done() const override { return done_.read(); }
  bool idle() const override { return idle_.read(); }
  void scalars(const ArrayScalars& s) override {
    nx.write(s.nx), ny.write(s.ny), slices.write(s.slices), descending.write(s.descending);
    phong.write(s.phong), front_to_back.write(s.front_to_back);
    termination_opacity.write(s.termination_opacity), regions.write(s.regions);
    for (int i = 0; i < 3; ++i) {
      light[i].write(static_cast<std::uint32_t>(s.light[i]));
      anisotropy[i].write(static_cast<std::uint32_t>(s.anisotropy[i]));
    }
    fade_reciprocal.write(s.fade_reciprocal);
  }
  void slices_allowed(std::uint32_t n) override { allowed.write(n); }
  void region_write(bool enable, int address, int field, std::uint64_t data) override {
    region_we.write(enable);
    region_address.write(static_cast<std::uint32_t>(address));
    region_field.write(static_cast<std::uint32_t>(field));
    region_data.write(data);
  }
  void table_write(bool enable, bool reflectance, int address, std::uint64_t data) override {
    table_we.write(enable), table_select.write(reflectance);
    table_address.write(static_cast<std::uint32_t>(address)), table_data.write(data);
  }
  void window(bool valid, std::uint32_t data) override {
    window_valid.write(valid);
    if (valid) window_data.write(data);
  }
  bool window_ready() const override { return window_ready_.read(); }
  void slice(bool valid, const Words& data) override {
    slice_valid.write(valid);
    if (valid) slice_data.write(PortValue<SliceData>::from(data));
  }
  bool slice_ready() const override { return slice_ready_.read(); }
  void buffer(bool select, const Words& address) override {
    buffer_select.write(select);
    buffer_address.write(PortValue<Address>::from(address));
  }
  void buffer_write(std::uint32_t pes, const Words& data) override {
    buffer_we.write(static_cast<PortType<P>>(pes));
    buffer_wdata.write(PortValue<Data>::from(data));
  }
  Words buffer_data() const override { return PortValue<Data>::to(buffer_rdata.read()); }
  std::uint32_t least_slices_done() const override {
    const Counts& counts = slices_done_.read();
    std::uint32_t least = 0xffffffffu;
    for (int p = 0; p < P; ++p) least = std::min(least, count_of(counts, p));
    return least;
  }
  Words link_words() const override { return PortValue<Words64>::to(link_words_.read()); }
  Words far_migrations() const override { return PortValue<Counts>::to(far_migrations_.read()); }
  void link_fault(bool armed) override { link_fault_.write(armed); }
  bool link_fault_fired() const override { return link_fault_fired_.read(); }
  void combine_start(bool level, int region) override {
    combine_start_.write(level);
    combine_region_.write(static_cast<std::uint32_t>(region));
  }
  bool combine_done() const override { return combine_done_.read(); }
  void combine_in(bool behind_valid_in, const Words& behind, bool front_valid_in,
                  const Words& front) override {
    behind_valid.write(behind_valid_in);
    if (behind_valid_in) behind_data.write(PortValue<Ray>::from(behind));
    front_valid.write(front_valid_in);
    if (front_valid_in) front_data.write(PortValue<Ray>::from(front));
  }
  bool behind_ready() const override { return behind_ready_.read(); }
  bool front_ready() const override { return front_ready_.read(); }
  void combined_ready(bool ready) override { combined_ready_.write(ready); }
  bool combined_valid() const override { return combined_valid_.read(); }
  Words combined() const override { return PortValue<Ray>::to(combined_data.read()); }
  void trace(sc_core::sc_trace_file* f) const override {
    sc_core::sc_trace(f, clk, "ap_clk");
    sc_core::sc_trace(f, rst_n, "ap_rst_n");
    sc_core::sc_trace(f, start_, "ap_start");
    sc_core::sc_trace(f, done_, "ap_done");
    sc_core::sc_trace(f, idle_, "ap_idle");
    sc_core::sc_trace(f, slice_data, "slice_TDATA");
    sc_core::sc_trace(f, slice_valid, "slice_TVALID");
    sc_core::sc_trace(f, slice_ready_, "slice_TREADY");
    sc_core::sc_trace(f, slices_done_, "slices_done");
  }

 private:
  using SliceData = PortType<16 * P>;
  using Address = PortType<AddressBits * P>;
  using Data = PortType<kWordBits * P>;
  using Counts = PortType<32 * P>;
  using Words64 = PortType<64 * P>;
  using Ray = PortType<4 * hw::kDefaultFormats.accum_bits>;
  sc_core::sc_signal<bool> clk{"ap_clk"}, rst_n{"ap_rst_n"}, start_{"ap_start"}, done_{"ap_done"};
  sc_core::sc_signal<bool> idle_{"ap_idle"}, ready_{"ap_ready"};
  sc_core::sc_signal<std::uint32_t> nx{"nx"}, ny{"ny"}, slices{"slices"};
  sc_core::sc_signal<bool> descending{"descending"}, phong{"phong"};
  sc_core::sc_signal<std::uint32_t> light[3], anisotropy[3];
  sc_core::sc_signal<std::uint64_t> fade_reciprocal{"fade_reciprocal"};
  sc_core::sc_signal<bool> front_to_back{"front_to_back"};
  sc_core::sc_signal<std::uint32_t> termination_opacity{"termination_opacity"};
  sc_core::sc_signal<bool> table_we{"table_we"}, table_select{"table_select"};
  sc_core::sc_signal<std::uint32_t> table_address{"table_address"};
  sc_core::sc_signal<std::uint64_t> table_data{"table_data"};
  sc_core::sc_signal<std::uint32_t> regions{"regions"};
  sc_core::sc_signal<bool> region_we{"region_we"};
  sc_core::sc_signal<std::uint32_t> region_address{"region_address"}, region_field{"region_field"};
  sc_core::sc_signal<std::uint64_t> region_data{"region_data"};
  sc_core::sc_signal<std::uint32_t> allowed{"slices_allowed"};
  sc_core::sc_signal<std::uint32_t> window_data{"window_TDATA"};
  sc_core::sc_signal<bool> window_valid{"window_TVALID"}, window_ready_{"window_TREADY"};
  sc_core::sc_signal<SliceData> slice_data{"slice_TDATA"};
  sc_core::sc_signal<bool> slice_valid{"slice_TVALID"}, slice_ready_{"slice_TREADY"};
  sc_core::sc_signal<bool> buffer_select{"buffer_select"};
  sc_core::sc_signal<PortType<P>> buffer_we{"buffer_we"};
  sc_core::sc_signal<Address> buffer_address{"buffer_address"};
  sc_core::sc_signal<Data> buffer_wdata{"buffer_wdata"}, buffer_rdata{"buffer_rdata"};
  sc_core::sc_signal<Counts> slices_done_{"slices_done"}, far_migrations_{"far_migrations"};
  sc_core::sc_signal<Words64> link_words_{"link_words"};
  sc_core::sc_signal<bool> link_fault_{"link_fault"}, link_fault_fired_{"link_fault_fired"};
  sc_core::sc_signal<bool> combine_start_{"combine_start"}, combine_done_{"combine_done"};
  sc_core::sc_signal<bool> combine_idle_{"combine_idle"};
  sc_core::sc_signal<std::uint32_t> combine_region_{"combine_region"};
  sc_core::sc_signal<Ray> behind_data{"behind_TDATA"}, front_data{"front_TDATA"};
  sc_core::sc_signal<Ray> combined_data{"combined_TDATA"};
  sc_core::sc_signal<bool> behind_valid{"behind_TVALID"}, behind_ready_{"behind_TREADY"};
  sc_core::sc_signal<bool> front_valid{"front_TVALID"}, front_ready_{"front_TREADY"};
  sc_core::sc_signal<bool> combined_valid_{"combined_TVALID"}, combined_ready_{"combined_TREADY"};
  ArrayModel geometry_;
  Model model;
};

}  // namespace

const ArrayModel* find_array_model(int pes) {
  for (const ArrayModel& m : kModels) {
    if (m.pes == pes) return &m;
  }
  return nullptr;
}

std::string array_model_pes() {
  std::string list;
  const std::size_t n = std::size(kModels);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) list += i + 1 == n ? " or " : ", ";
    list += std::to_string(kModels[i].pes);
  }
  return list;
}

std::unique_ptr<ArrayPins> make_array_pins(const ArrayModel& m, const char* name) {
#define ERP_ARRAY_MODEL_PINS(P, COLUMNS, ROWS, RAYS, WINDOW)                             \
  if (m.pes == P) {                                                                      \
    return std::make_unique<                                                             \
        PinsOf<P, rtl::bank_memory_bits(RAYS, WINDOW) + 4, Vsc_pe_array_p##P>>(name, m); \
  }
  ERP_ARRAY_MODELS(ERP_ARRAY_MODEL_PINS)
#undef ERP_ARRAY_MODEL_PINS
  throw std::logic_error("make_array_pins: no array verilated for " + std::to_string(m.pes) +
                         " PEs");
}

}  // namespace erp::cosim
