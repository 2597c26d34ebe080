// The port-aware memory pricing: what a Yosys dump says of each $mem cell, and the macro model
// of constraints/sram.json (more ports cost more, tiny or many-ported memories go to flip-flops,
// a bad model file is refused).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "estimate/sram_macros.h"
#include "reference/error.h"

namespace erp::estimate {
namespace {

// Two cells as Yosys' `dump t:$mem_v2` prints them (parameters abridged).
constexpr const char* kDump = R"(
  attribute \src "pe.sv:12.5"
  cell $mem_v2 \bank.g_memory[0].words
    parameter \ABITS 15
    parameter \INIT 1'x
    parameter \MEMID "\\bank.g_memory[0].words"
    parameter \RD_PORTS 1
    parameter \SIZE 32768
    parameter \WIDTH 80
    parameter \WR_PORTS 1
    connect \RD_DATA \read_data
  end
  cell $mem_v2 $flatten\banks.$auto$mem.cc:1$7
    parameter \MEMID "\\banks.g_slot3[1].g_parity[0].own.words"
    parameter \RD_PORTS 2
    parameter \SIZE 4096
    parameter \WIDTH 16
    parameter \WR_PORTS 1
  end
)";

TEST(SramMacros, ParsesEachMemCell) {
  const std::vector<RtlMemory> m = parse_memory_dump(kDump);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "bank.g_memory[0].words");
  EXPECT_EQ(m[0].words, 32768);
  EXPECT_EQ(m[0].width, 80);
  EXPECT_EQ(m[0].read_ports, 1);
  EXPECT_EQ(m[0].write_ports, 1);
  EXPECT_EQ(m[1].name, "banks.g_slot3[1].g_parity[0].own.words");
  EXPECT_EQ(m[1].bits(), 4096 * 16);
  EXPECT_EQ(m[1].read_ports, 2);
}

TEST(SramMacros, AReadPortMoreCostsMore) {
  const SramModel model = read_sram_model(default_sram_model_path());
  RtlMemory m{"m", 4096, 16, 1, 1};
  const PricedMemory one = price(model, m);
  m.read_ports = 2;
  const PricedMemory two = price(model, m);
  EXPECT_EQ(one.kind->name, "1R1W");
  EXPECT_EQ(two.kind->name, "2R1W");
  EXPECT_GT(two.um2, one.um2);
  // A third read port: no macro has it, the registers do, and they cost more again.
  m.read_ports = 3;
  const PricedMemory three = price(model, m);
  EXPECT_EQ(three.kind->name, "flip-flops");
  EXPECT_GT(three.um2, two.um2);
}

TEST(SramMacros, TinyMemoriesAreCheaperAsRegisters) {
  const SramModel model = read_sram_model(default_sram_model_path());
  // Four 16-bit words: a macro's periphery alone is more than 64 flip-flops.
  const PricedMemory p = price(model, {"fifo", 4, 16, 1, 1});
  EXPECT_EQ(p.kind->name, "flip-flops");
  EXPECT_DOUBLE_EQ(p.um2, 64 * (96.0 + 2 * 48.0));
}

TEST(SramMacros, EveryKindSaysWhy) {
  const SramModel model = read_sram_model(default_sram_model_path());
  ASSERT_GE(model.kinds.size(), 4u);
  for (const MacroKind& k : model.kinds) EXPECT_GT(k.why.size(), 40u) << k.name;
}

TEST(SramMacros, BadModelFilesAreRefused) {
  const std::string path = ::testing::TempDir() + "erp_bad_sram.json";
  EXPECT_THROW(read_sram_model(path + ".missing"), InputError);
  std::ofstream(path) << R"({"macros": [{"name": "x", "read_ports": 0, "write_ports": 1,
      "um2_per_bit": 1, "periphery_um2": 0, "why": "none"}]})";
  EXPECT_THROW(read_sram_model(path), InputError);
  std::ofstream(path) << "{not json";
  EXPECT_THROW(read_sram_model(path), InputError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace erp::estimate
