#pragma once
// A Verilated model with its clock, reset and optional waves, for benches that drive ports
// themselves (control handshakes, several streams).

#include <verilated.h>
#include <verilated_vcd_c.h>

#include <memory>

#include "axis_bench.h"

namespace erp::rtl {

template <typename Model>
struct Harness {
  std::unique_ptr<VerilatedContext> context = std::make_unique<VerilatedContext>();
  std::unique_ptr<Model> model;
  std::unique_ptr<VerilatedVcdC> waves;
  BenchResult result;

  explicit Harness(const BenchOptions& options) {
    if (options.trace) context->traceEverOn(true);
    model = std::make_unique<Model>(context.get());
    if (options.trace) {
      waves = std::make_unique<VerilatedVcdC>();
      model->trace(waves.get(), 99);
      waves->open(options.trace_path.c_str());
    }
  }
  ~Harness() {
    if (waves) waves->close();
    model->final();
  }
  void tick() {
    model->ap_clk = 1;
    model->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    model->ap_clk = 0;
    model->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    ++result.cycles;
  }
  void reset() {
    model->ap_rst_n = 0;
    for (int i = 0; i < 4; ++i) tick();
    model->ap_rst_n = 1;
  }
};

}  // namespace erp::rtl
