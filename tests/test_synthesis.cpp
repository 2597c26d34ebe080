// The estimate's Yosys flow with a strapped input (UnitRequest::strapped, as pe.sv's ring position
// `id` is synthesised): the input tied to its constant folds the logic it feeds as a parameter of
// that value would, and a free input keeps it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "estimate/synthesis.h"

namespace fs = std::filesystem;
using erp::estimate::synthesise;
using erp::estimate::SynthesisSetup;
using erp::estimate::UnitRequest;
using erp::estimate::UnitResult;

namespace {

// A register of a * 3 plus an offset: the offset an input, id (`strapped_unit`), or a parameter,
// OFFSET (`parameter_unit`).
constexpr const char* kUnits = R"(
module strapped_unit (input logic ap_clk, input logic [7:0] id, input logic [7:0] a,
                      output logic [7:0] q);
  always_ff @(posedge ap_clk) q <= a * 8'd3 + id;
endmodule
module parameter_unit #(parameter int OFFSET = 0) (input logic ap_clk, input logic [7:0] a,
                                                   output logic [7:0] q);
  always_ff @(posedge ap_clk) q <= a * 8'd3 + 8'(OFFSET);
endmodule
)";

class Synthesis : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("erp_test_synthesis_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "units.sv") << kUnits;
    setup_ = erp::estimate::default_setup();
    setup_.cache_dir = (dir_ / "cache").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  UnitResult run(const std::string& top, std::map<std::string, long long> parameters,
                 std::map<std::string, std::string> strapped) {
    UnitRequest r;
    r.top = top;
    r.sources = {(dir_ / "units.sv").string()};
    r.parameters = std::move(parameters);
    r.strapped = std::move(strapped);
    return synthesise(r, setup_);
  }

  fs::path dir_;
  SynthesisSetup setup_;
};

TEST_F(Synthesis, StrappedInputFoldsAsAParameter) {
  const UnitResult free = run("strapped_unit", {}, {});
  const UnitResult strapped = run("strapped_unit", {}, {{"id", "8'd5"}});
  const UnitResult parameter = run("parameter_unit", {{"OFFSET", 5}}, {});
  std::printf("cells: id free %lld, strapped to 5 %lld, a parameter of 5 %lld\n", free.cells,
              strapped.cells, parameter.cells);
  EXPECT_EQ(strapped.flip_flops, 8);
  EXPECT_EQ(free.flip_flops, 8);
  EXPECT_LT(strapped.cells, free.cells);  // the adder of id is gone
  EXPECT_EQ(strapped.cells, parameter.cells);
  EXPECT_DOUBLE_EQ(strapped.logic_um2, parameter.logic_um2);
}

TEST_F(Synthesis, StrappedValueMatters) {
  // a * 3 + 0 needs no adder, a * 3 + 5 does: the value reaches the logic, not only the tie.
  const UnitResult zero = run("strapped_unit", {}, {{"id", "8'd0"}});
  const UnitResult five = run("strapped_unit", {}, {{"id", "8'd5"}});
  EXPECT_LT(zero.cells, five.cells);
  EXPECT_EQ(zero.cells, run("parameter_unit", {{"OFFSET", 0}}, {}).cells);
}

TEST_F(Synthesis, MemoryInventoryIsTheRtlsDeclaration) {
  // The column banks' memory as slice_store.sv instantiates it: one write port, two reads.
  UnitRequest r;
  r.top = "bank_memory";
  r.sources = {ERP_SOURCE_DIR "/hls/rtl/bank_memory.sv"};
  r.parameters = {{"WIDTH", 12}, {"WORDS", 300}};
  const std::vector<erp::estimate::RtlMemory> m = erp::estimate::memory_inventory(r, setup_);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].name, "words");
  EXPECT_EQ(m[0].words, 300);
  EXPECT_EQ(m[0].width, 12);
  EXPECT_EQ(m[0].read_ports, 2);
  EXPECT_EQ(m[0].write_ports, 1);
  // Cached: the same request reads the same list back.
  EXPECT_EQ(erp::estimate::memory_inventory(r, setup_)[0].bits(), 3600);
}

}  // namespace
