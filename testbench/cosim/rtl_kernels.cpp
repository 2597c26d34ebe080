#include "testbench/cosim/rtl_kernels.h"

#include <tlm_utils/tlm_quantumkeeper.h>

#include <chrono>
#include <sstream>

#include "Vsc_compositor.h"
#include "Vsc_ray_stepper.h"
#include "Vsc_resampler.h"
#include "Vsc_sampler.h"
#include "Vsc_shader.h"
#include "reference/error.h"
#include "testbench/cosim/axis_transactor.h"

namespace erp::cosim {

using tlm_model::Stage;

namespace {

constexpr int kAccum = hw::kDefaultFormats.accum_bits;
using RgbaPort = PortType<4 * kAccum>;

template <typename T>
sc_core::sc_signal<T> signal(const std::string& lane, const char* port) {
  return sc_core::sc_signal<T>((lane + "_" + port).c_str());
}

}  // namespace

void check_rtl_formats(const hw::Formats& formats) {
  for (const hw::FormatField& field : hw::kFormatFields) {
    if (formats.*field.member != hw::kDefaultFormats.*field.member) {
      throw InputError(std::string("--bits: the RTL is built for ") + field.name + " = " +
                       std::to_string(hw::kDefaultFormats.*field.member) +
                       " (constraints/formats.json); cosim cannot change it with --bits or "
                       "--constraints");
    }
  }
}

StageSet parse_stage_set(const std::string& text) {
  StageSet set{};
  if (text == "all") {
    set.fill(true);
    return set;
  }
  std::stringstream list(text);
  std::string name;
  bool any = false;
  while (std::getline(list, name, ',')) {
    tlm_model::Stage stage;
    if (!tlm_model::parse_stage(name, stage)) {
      throw InputError("--rtl: unknown stage '" + name +
                       "' (stepper, sampler, shader, compositor, resampler or all)");
    }
    set[static_cast<int>(stage)] = true;
    any = true;
  }
  if (!any) throw InputError("--rtl needs at least one stage");
  return set;
}

// The ap_ctrl_hs block handshake: ap_start for the first clock of a burst, then wait for
// ap_done (not in the start cycle, which may still show the last burst's).
struct BlockControl {
  explicit BlockControl(const std::string& lane)
      : start(signal<bool>(lane, "ap_start")),
        done(signal<bool>(lane, "ap_done")),
        idle(signal<bool>(lane, "ap_idle")),
        ready(signal<bool>(lane, "ap_ready")) {}
  template <typename Model>
  void bind(Model& model) {
    model.ap_start(start), model.ap_done(done), model.ap_idle(idle), model.ap_ready(ready);
  }
  void begin() { started = finished = false; }
  void drive() { start.write(!started); }
  void edge() {
    if (started && done.read()) finished = true;
    started = true;
  }
  void trace(sc_core::sc_trace_file* f) const {
    sc_core::sc_trace(f, start, start.name());
    sc_core::sc_trace(f, done, done.name());
  }

  sc_core::sc_signal<bool> start, done, idle, ready;
  bool started = false, finished = false;
};

// The ray stepper: registers and ap_start, then rays * slices positions.
class StepperLane : public Lane {
 public:
  explicit StepperLane(const std::string& name)
      : Lane(name),
        control(name),
        first_position(signal<std::uint64_t>(name, "first_position")),
        first_spacing(signal<std::uint64_t>(name, "first_spacing")),
        position_step(signal<std::uint64_t>(name, "position_step")),
        spacing_step(signal<std::uint64_t>(name, "spacing_step")),
        rays(signal<std::uint32_t>(name, "rays")),
        voxels(signal<std::uint32_t>(name, "voxels")),
        slices(signal<std::uint32_t>(name, "slices")),
        positions(name + "_positions"),
        model((name + "_rtl").c_str()) {
    model.ap_clk(clock), model.ap_rst_n(reset_n);
    control.bind(model);
    model.first_position(first_position);
    model.first_spacing(first_spacing), model.position_step(position_step);
    model.spacing_step(spacing_step), model.rays(rays), model.voxels(voxels), model.slices(slices);
    model.positions_TDATA(positions.data), model.positions_TVALID(positions.valid);
    model.positions_TREADY(positions.ready);
  }
  void begin(const tlm_model::StepperBurst& b) {
    first_position.write(static_cast<std::uint64_t>(b.regs.first_position));
    first_spacing.write(static_cast<std::uint64_t>(b.regs.first_spacing));
    position_step.write(static_cast<std::uint64_t>(b.regs.position_step));
    spacing_step.write(static_cast<std::uint64_t>(b.regs.spacing_step));
    rays.write(static_cast<std::uint32_t>(b.regs.rays));
    voxels.write(static_cast<std::uint32_t>(b.regs.voxels));
    slices.write(static_cast<std::uint32_t>(b.slices));
    positions.expect(static_cast<std::size_t>(b.regs.rays) * b.slices);
    control.begin();
  }
  void collect(tlm_model::StepperBurst& b) const {
    b.positions.clear();
    for (const Words& w : positions.beats) b.positions.push_back(rtl::unpack_position(w));
  }
  void drive() override {
    control.drive();
    positions.drive();
  }
  void edge() override {
    control.edge();
    positions.edge();
  }
  bool finished() const override { return positions.complete() && control.finished; }
  void trace(sc_core::sc_trace_file* f) const override {
    Lane::trace(f);
    control.trace(f);
    positions.trace(f);
  }
  std::size_t burst_beats() const override { return positions.expected(); }
  void drive_idle() override {
    control.start.write(false);
    positions.ready.write(false);
  }
  void pace(Pacer* p) override { positions.pacer = p; }

  BlockControl control;
  sc_core::sc_signal<std::uint64_t> first_position, first_spacing, position_step, spacing_step;
  sc_core::sc_signal<std::uint32_t> rays, voxels, slices;
  TypedSink<std::uint64_t> positions;
  Vsc_ray_stepper model;
};

// The sampler: nx, ny, count and ap_start; the slice's voxels, then the requests.
class SamplerLane : public Lane {
 public:
  explicit SamplerLane(const std::string& name)
      : Lane(name),
        control(name),
        nx(signal<std::uint32_t>(name, "nx")),
        ny(signal<std::uint32_t>(name, "ny")),
        count(signal<std::uint32_t>(name, "count")),
        voxels(name + "_voxels"),
        requests(name + "_requests"),
        samples(name + "_samples"),
        model((name + "_rtl").c_str()) {
    model.ap_clk(clock), model.ap_rst_n(reset_n);
    control.bind(model);
    model.nx(nx), model.ny(ny), model.count(count);
    model.voxels_TDATA(voxels.data), model.voxels_TVALID(voxels.valid);
    model.voxels_TREADY(voxels.ready);
    model.requests_TDATA(requests.data), model.requests_TVALID(requests.valid);
    model.requests_TREADY(requests.ready);
    model.samples_TDATA(samples.data), model.samples_TVALID(samples.valid);
    model.samples_TREADY(samples.ready);
  }
  void begin(const tlm_model::SamplerBurst& b) {
    nx.write(static_cast<std::uint32_t>(b.nx));
    ny.write(static_cast<std::uint32_t>(b.ny));
    count.write(static_cast<std::uint32_t>(b.requests.size()));
    std::vector<Words> words(static_cast<std::size_t>(b.nx) * b.ny);
    for (std::size_t i = 0; i < words.size(); ++i) words[i] = {b.slice[i]};
    load_words_ = words.size();
    voxels.load(std::move(words));
    std::vector<Words> reqs;
    reqs.reserve(b.requests.size());
    for (const auto& q : b.requests) reqs.push_back(rtl::pack_sampler_request(q));
    requests.load(std::move(reqs));
    samples.expect(b.requests.size());
    control.begin();
  }
  void collect(tlm_model::SamplerBurst& b) const {
    b.samples.clear();
    for (const Words& w : samples.beats) b.samples.push_back(static_cast<std::uint16_t>(w[0]));
  }
  void drive() override {
    control.drive();
    voxels.drive();
    requests.drive();
    samples.drive();
  }
  void edge() override {
    control.edge();
    voxels.edge();
    requests.edge();
    samples.edge();
  }
  bool finished() const override { return samples.complete() && control.finished; }
  void trace(sc_core::sc_trace_file* f) const override {
    Lane::trace(f);
    control.trace(f);
    voxels.trace(f);
    requests.trace(f);
    samples.trace(f);
  }
  std::size_t burst_beats() const override { return samples.expected() + load_words_; }
  void drive_idle() override {
    control.start.write(false);
    voxels.valid.write(false);
    requests.valid.write(false);
    samples.ready.write(false);
  }
  void pace(Pacer* p) override { voxels.pacer = requests.pacer = samples.pacer = p; }

  BlockControl control;
  sc_core::sc_signal<std::uint32_t> nx, ny, count;
  TypedSource<std::uint32_t> voxels;
  TypedSource<std::uint64_t> requests;
  TypedSink<std::uint32_t> samples;
  Vsc_sampler model;

 private:
  std::size_t load_words_ = 0;  // the signals show what begin() wrote only a delta later
};

// The shader: tables through the table write port, registers as plain ports, then requests.
class ShaderLane : public Lane {
 public:
  explicit ShaderLane(const std::string& name)
      : Lane(name),
        table_we(signal<bool>(name, "table_we")),
        table_select(signal<bool>(name, "table_select")),
        phong(signal<bool>(name, "phong")),
        table_address(signal<std::uint32_t>(name, "table_address")),
        light_x(signal<std::uint32_t>(name, "light_x")),
        light_y(signal<std::uint32_t>(name, "light_y")),
        light_z(signal<std::uint32_t>(name, "light_z")),
        anisotropy_x(signal<std::uint32_t>(name, "anisotropy_x")),
        anisotropy_y(signal<std::uint32_t>(name, "anisotropy_y")),
        anisotropy_z(signal<std::uint32_t>(name, "anisotropy_z")),
        table_data(signal<std::uint64_t>(name, "table_data")),
        fade_reciprocal(signal<std::uint64_t>(name, "fade_reciprocal")),
        requests(name + "_requests"),
        colours(name + "_colours"),
        model((name + "_rtl").c_str()) {
    model.ap_clk(clock), model.ap_rst_n(reset_n), model.table_we(table_we);
    model.table_select(table_select), model.table_address(table_address);
    model.table_data(table_data), model.light_x(light_x), model.light_y(light_y);
    model.light_z(light_z), model.anisotropy_x(anisotropy_x), model.anisotropy_y(anisotropy_y);
    model.anisotropy_z(anisotropy_z), model.fade_reciprocal(fade_reciprocal), model.phong(phong);
    model.requests_TDATA(requests.data), model.requests_TVALID(requests.valid);
    model.requests_TREADY(requests.ready);
    model.colours_TDATA(colours.data), model.colours_TVALID(colours.valid);
    model.colours_TREADY(colours.ready);
  }
  // The tables as table-port writes, one entry per clock; the registers stay on their ports.
  void begin_tables(const hw::ShaderTables& t, const hw::ShaderRegisters& regs) {
    table_writes_ = rtl::shader_table_writes(t);
    next_write_ = 0;
    light_x.write(static_cast<std::uint32_t>(regs.light[0]));
    light_y.write(static_cast<std::uint32_t>(regs.light[1]));
    light_z.write(static_cast<std::uint32_t>(regs.light[2]));
    anisotropy_x.write(static_cast<std::uint32_t>(regs.anisotropy[0]));
    anisotropy_y.write(static_cast<std::uint32_t>(regs.anisotropy[1]));
    anisotropy_z.write(static_cast<std::uint32_t>(regs.anisotropy[2]));
    fade_reciprocal.write(static_cast<std::uint64_t>(regs.fade_reciprocal));
    phong.write(regs.phong);
    requests.load({});
    colours.expect(0);
  }
  void begin(const tlm_model::ShaderBurst& b) {
    std::vector<Words> reqs;
    reqs.reserve(b.requests.size());
    for (const auto& q : b.requests) reqs.push_back(rtl::pack_shader_request(q));
    requests.load(std::move(reqs));
    colours.expect(b.requests.size());
  }
  void collect(tlm_model::ShaderBurst& b) const {
    b.colours.clear();
    for (const Words& w : colours.beats) b.colours.push_back(rtl::unpack_rgba(w, kAccum));
  }
  void drive() override {
    const bool writing = next_write_ < table_writes_.size();
    table_we.write(writing);
    if (writing) {
      const rtl::TableWrite& w = table_writes_[next_write_];
      table_select.write(w.reflectance);
      table_address.write(static_cast<std::uint32_t>(w.address));
      table_data.write(w.data);
    }
    requests.drive();
    colours.drive();
  }
  void edge() override {
    if (next_write_ < table_writes_.size()) ++next_write_;
    requests.edge();
    colours.edge();
  }
  bool finished() const override {
    return next_write_ >= table_writes_.size() && requests.drained() && colours.complete();
  }
  void trace(sc_core::sc_trace_file* f) const override {
    Lane::trace(f);
    sc_core::sc_trace(f, table_we, table_we.name());
    requests.trace(f);
    colours.trace(f);
  }
  std::size_t burst_beats() const override { return table_writes_.size() + colours.expected(); }
  void drive_idle() override {
    table_we.write(false);
    requests.valid.write(false);
    colours.ready.write(false);
  }
  void pace(Pacer* p) override { requests.pacer = colours.pacer = p; }

  sc_core::sc_signal<bool> table_we, table_select, phong;
  sc_core::sc_signal<std::uint32_t> table_address, light_x, light_y, light_z, anisotropy_x,
      anisotropy_y, anisotropy_z;
  sc_core::sc_signal<std::uint64_t> table_data, fade_reciprocal;
  TypedSource<PortType<112>> requests;
  TypedSink<RgbaPort> colours;
  Vsc_shader model;

 private:
  std::vector<rtl::TableWrite> table_writes_;
  std::size_t next_write_ = 0;
};

// One stream in, one out: the compositor and the resampler.
template <typename Model, int InBits>
class StreamLane : public Lane {
 public:
  StreamLane(const std::string& name, const char* in_port, const char* out_port)
      : Lane(name),
        in(name + "_" + in_port),
        out(name + "_" + out_port),
        model((name + "_rtl").c_str()) {
    model.ap_clk(clock), model.ap_rst_n(reset_n);
  }
  void begin(std::vector<Words> beats) {
    out.expect(beats.size());
    in.load(std::move(beats));
  }
  void drive() override {
    in.drive();
    out.drive();
  }
  void edge() override {
    in.edge();
    out.edge();
  }
  bool finished() const override { return in.drained() && out.complete(); }
  void trace(sc_core::sc_trace_file* f) const override {
    Lane::trace(f);
    in.trace(f);
    out.trace(f);
  }
  std::size_t burst_beats() const override { return out.expected(); }
  void drive_idle() override {
    in.valid.write(false);
    out.ready.write(false);
  }
  void pace(Pacer* p) override { in.pacer = out.pacer = p; }

  TypedSource<PortType<InBits>> in;
  TypedSink<RgbaPort> out;
  Model model;
};

class CompositorLane : public StreamLane<Vsc_compositor, 8 * kAccum> {
 public:
  explicit CompositorLane(const std::string& name) : StreamLane(name, "beats", "rays") {
    model.beats_TDATA(in.data), model.beats_TVALID(in.valid), model.beats_TREADY(in.ready);
    model.rays_TDATA(out.data), model.rays_TVALID(out.valid), model.rays_TREADY(out.ready);
  }
  void begin(const tlm_model::CompositorBurst& b) {
    std::vector<Words> beats;
    beats.reserve(b.beats.size());
    for (const auto& beat : b.beats) beats.push_back(rtl::pack_compositor_beat(beat, kAccum));
    StreamLane::begin(std::move(beats));
  }
  void collect(tlm_model::CompositorBurst& b) const {
    b.rays.clear();
    for (const Words& w : out.beats) b.rays.push_back(rtl::unpack_rgba(w, kAccum));
  }
};

class ResamplerLane : public StreamLane<Vsc_resampler, 36 * kAccum> {
 public:
  explicit ResamplerLane(const std::string& name) : StreamLane(name, "windows", "rays") {
    model.windows_TDATA(in.data), model.windows_TVALID(in.valid), model.windows_TREADY(in.ready);
    model.rays_TDATA(out.data), model.rays_TVALID(out.valid), model.rays_TREADY(out.ready);
  }
  void begin(const tlm_model::ResamplerBurst& b) {
    std::vector<Words> windows;
    windows.reserve(b.windows.size());
    for (const auto& w : b.windows) windows.push_back(rtl::pack_merge_window(w, kAccum));
    StreamLane::begin(std::move(windows));
  }
  void collect(tlm_model::ResamplerBurst& b) const {
    b.rays.clear();
    for (const Words& w : out.beats) b.rays.push_back(rtl::unpack_rgba(w, kAccum));
  }
};

RtlKernels::RtlKernels(const StageSet& rtl, int pes, const hw::PipelineParams& params,
                       const hw::Formats& formats, double pin_rate, std::uint64_t seed)
    : rtl_(rtl),
      params_(params),
      period_(1e3 / params.clock_mhz, sc_core::SC_NS),
      golden_(params, formats, 1e3 / params.clock_mhz),
      pacer_(std::make_unique<Pacer>(pin_rate, seed)) {
  if (!(pin_rate > 0 && pin_rate <= 1)) throw InputError("--pin-rate must be in (0, 1]");
  auto build = [&](Stage stage, auto& models, int count, const char* kind) {
    using LaneT = typename std::decay_t<decltype(models)>::value_type::element_type;
    if (!is_rtl(stage)) return;
    for (int i = 0; i < count; ++i) {
      models.push_back(std::make_unique<LaneT>(std::string(kind) + std::to_string(i)));
    }
  };
  build(Stage::kStepper, steppers_, 2, "stepper");
  build(Stage::kSampler, samplers_, pes, "sampler");
  build(Stage::kShader, shaders_, pes, "shader");
  build(Stage::kCompositor, compositors_, pes, "compositor");
  build(Stage::kResampler, resamplers_, pes, "resampler");
  if (pin_rate < 1) {
    for (Lane* l : all_lanes()) l->pace(pacer_.get());
  }
}

std::vector<Lane*> RtlKernels::all_lanes() const {
  std::vector<Lane*> lanes;
  auto add = [&](const auto& models) {
    for (const auto& m : models) lanes.push_back(m.get());
  };
  add(steppers_), add(samplers_), add(shaders_), add(compositors_), add(resamplers_);
  return lanes;
}

RtlKernels::~RtlKernels() = default;

void RtlKernels::trace(sc_core::sc_trace_file* f) {
  for (Lane* l : all_lanes()) l->trace(f);
}

template <typename LaneT, typename Burst>
long long RtlKernels::run_rtl(Stage stage, std::vector<std::unique_ptr<LaneT>>& models,
                              std::vector<Burst>& bursts, tlm_utils::tlm_quantumkeeper& qk) {
  if (bursts.size() > models.size()) {
    throw std::logic_error("RTL " + std::string(tlm_model::stage_name(stage)) + ": " +
                           std::to_string(bursts.size()) + " lanes for " +
                           std::to_string(models.size()) + " models");
  }
  qk.sync();  // the pins move at the present time
  std::vector<Lane*> active;
  for (std::size_t i = 0; i < bursts.size(); ++i) {
    if (tlm_model::burst_beats(bursts[i]) == 0) continue;
    models[i]->begin(bursts[i]);
    active.push_back(models[i].get());
  }
  const auto start = std::chrono::steady_clock::now();
  const long long cycles = clock_lanes(active, period_);
  Speed& s = speed_[static_cast<int>(stage)];
  s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.cycles += cycles;
  s.lane_cycles += cycles * static_cast<long long>(active.size());
  for (std::size_t i = 0; i < bursts.size(); ++i) {
    if (tlm_model::burst_beats(bursts[i]) > 0) models[i]->collect(bursts[i]);
  }
  return cycles;
}

long long RtlKernels::load_tables(const hw::ShaderTables& tables, const hw::ShaderRegisters& regs,
                                  tlm_utils::tlm_quantumkeeper& qk) {
  if (!is_rtl(Stage::kShader)) return golden_.load_tables(tables, regs, qk);
  qk.sync();
  std::vector<Lane*> lanes;
  for (auto& s : shaders_) {
    s->begin_tables(tables, regs);
    lanes.push_back(s.get());
  }
  const auto start = std::chrono::steady_clock::now();
  const long long cycles = clock_lanes(lanes, period_);
  tables_.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tables_.cycles += cycles;
  tables_.lane_cycles += cycles * static_cast<long long>(lanes.size());
  return cycles;
}

long long RtlKernels::run(std::vector<tlm_model::StepperBurst>& lanes,
                          tlm_utils::tlm_quantumkeeper& qk) {
  return is_rtl(Stage::kStepper) ? run_rtl(Stage::kStepper, steppers_, lanes, qk)
                                 : golden_.run(lanes, qk);
}
long long RtlKernels::run(std::vector<tlm_model::SamplerBurst>& lanes,
                          tlm_utils::tlm_quantumkeeper& qk) {
  return is_rtl(Stage::kSampler) ? run_rtl(Stage::kSampler, samplers_, lanes, qk)
                                 : golden_.run(lanes, qk);
}
long long RtlKernels::run(std::vector<tlm_model::ShaderBurst>& lanes,
                          tlm_utils::tlm_quantumkeeper& qk) {
  return is_rtl(Stage::kShader) ? run_rtl(Stage::kShader, shaders_, lanes, qk)
                                : golden_.run(lanes, qk);
}
long long RtlKernels::run(std::vector<tlm_model::CompositorBurst>& lanes,
                          tlm_utils::tlm_quantumkeeper& qk) {
  return is_rtl(Stage::kCompositor) ? run_rtl(Stage::kCompositor, compositors_, lanes, qk)
                                    : golden_.run(lanes, qk);
}
long long RtlKernels::run(std::vector<tlm_model::ResamplerBurst>& lanes,
                          tlm_utils::tlm_quantumkeeper& qk) {
  return is_rtl(Stage::kResampler) ? run_rtl(Stage::kResampler, resamplers_, lanes, qk)
                                   : golden_.run(lanes, qk);
}

nlohmann::json RtlKernels::report() const {
  auto speed_json = [](const Speed& s) {
    return nlohmann::json{{"cycles", s.cycles},
                          {"instance_cycles", s.lane_cycles},
                          {"wall_seconds", s.seconds},
                          {"cycles_per_second", s.seconds > 0 ? s.cycles / s.seconds : 0.0}};
  };
  nlohmann::json stages = nlohmann::json::object();
  Speed total = tables_;
  for (int i = 0; i < tlm_model::kStageCount; ++i) {
    if (!rtl_[i]) continue;
    stages[tlm_model::stage_name(static_cast<Stage>(i))] = speed_json(speed_[i]);
    total.cycles += speed_[i].cycles;
    total.lane_cycles += speed_[i].lane_cycles;
    total.seconds += speed_[i].seconds;
  }
  if (is_rtl(Stage::kShader)) stages["shader_tables"] = speed_json(tables_);
  return {{"stages", stages}, {"total", speed_json(total)}};
}

}  // namespace erp::cosim
