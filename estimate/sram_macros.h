#pragma once
// The on-chip memory macro model (constraints/sram.json): each RTL memory, as Yosys infers it,
// priced by its ports. A memory takes the cheapest kind with at least its read and write ports:
// a macro costs its bits at the kind's area a bit plus a fixed periphery; flip-flops cost a
// cell a bit and a multiplexer a bit for each port.

#include <string>
#include <vector>

#include "estimate/synthesis.h"

namespace erp::estimate {

struct MacroKind {
  std::string name;
  int read_ports = 0, write_ports = 0;
  bool shared_port = false;  // read and write on one address: no $mem cell says so
  double um2_per_bit = 0, per_port_um2_per_bit = 0, periphery_um2 = 0;
  std::string why;
  double area_um2(const RtlMemory& m) const {
    return static_cast<double>(m.bits()) *
               (um2_per_bit + per_port_um2_per_bit * (m.read_ports + m.write_ports)) +
           periphery_um2;
  }
};

struct SramModel {
  std::vector<MacroKind> kinds;
  std::string source;  // the file it was read from
};

// Throws InputError naming the file and the problem.
SramModel read_sram_model(const std::string& path);
// constraints/sram.json of the source tree.
std::string default_sram_model_path();

struct PricedMemory {
  const MacroKind* kind = nullptr;
  double um2 = 0;
};
// The cheapest kind with the memory's ports (flip-flops, with any number, always qualify).
PricedMemory price(const SramModel& model, const RtlMemory& memory);

}  // namespace erp::estimate
