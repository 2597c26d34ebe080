#include "estimate/sram_macros.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "reference/error.h"

namespace erp::estimate {

std::string default_sram_model_path() { return ERP_CONSTRAINTS_DIR "/sram.json"; }

SramModel read_sram_model(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the SRAM macro model '" + path + "'");
  SramModel model;
  model.source = path;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const nlohmann::json& k : j.at("macros")) {
      MacroKind kind;
      kind.name = k.at("name").get<std::string>();
      kind.read_ports = k.at("read_ports").get<int>();
      kind.write_ports = k.at("write_ports").get<int>();
      kind.shared_port = k.value("shared_port", false);
      kind.um2_per_bit = k.at("um2_per_bit").get<double>();
      kind.per_port_um2_per_bit = k.value("per_port_um2_per_bit", 0.0);
      kind.periphery_um2 = k.at("periphery_um2").get<double>();
      kind.why = k.at("why").get<std::string>();
      if (kind.read_ports < 1 || kind.write_ports < 1 || !(kind.um2_per_bit > 0) ||
          kind.per_port_um2_per_bit < 0 || kind.periphery_um2 < 0) {
        throw InputError("'" + path + "': macro '" + kind.name +
                         "' needs ports of 1 or more and areas of 0 or more");
      }
      model.kinds.push_back(kind);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + path + "' is not an SRAM macro model: " + e.what());
  }
  bool any = false;
  for (const MacroKind& k : model.kinds) any = any || !k.shared_port;
  if (!any) throw InputError("'" + path + "' has no macro an RTL memory can take");
  return model;
}

PricedMemory price(const SramModel& model, const RtlMemory& m) {
  PricedMemory best;
  for (const MacroKind& k : model.kinds) {
    if (k.shared_port || k.read_ports < m.read_ports || k.write_ports < m.write_ports) continue;
    const double um2 = k.area_um2(m);
    if (!best.kind || um2 < best.um2) best = {&k, um2};
  }
  if (!best.kind) {
    throw InputError("the SRAM macro model '" + model.source + "' has no kind with " +
                     std::to_string(m.read_ports) + " read and " + std::to_string(m.write_ports) +
                     " write ports (" + m.name + ")");
  }
  return best;
}

}  // namespace erp::estimate
