#include "app/model_options.h"

#include <cstdio>

#include "host/constraints.h"
#include "host/formats_text.h"
#include "reference/error.h"
#include "reference/stats.h"
#include "reference/warp.h"

namespace erp::app {

void ModelOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--method", method,
                 "er, under or over (and for render: reference, the image-order ground truth)")
      ->capture_default_str();
  cmd.add_option("--order", order, "b2f (merge) or f2b (split, early termination)")
      ->capture_default_str();
  cmd.add_option("--shading", shading, "phong or none")->capture_default_str();
  cmd.add_option("--warp-filter", warp_filter,
                 "baseplane to image: footprint (tent widened to the pixel's footprint), "
                 "bilinear or gaussian")
      ->capture_default_str();
  cmd.add_option("--bits", bits,
                 "Fixed-point widths NAME=BITS[,...] over constraints/formats.json");
  cmd.add_option("--constraints", constraints,
                 "A folder with formats.json and pipeline.json to use instead of the built-in "
                 "constraints/ (same layout and ranges)");
}

RenderOptions ModelOptions::render_options() const {
  RenderOptions o;
  o.method = parse_method(method);
  o.order = parse_order(order);
  o.shading = parse_shading(shading);
  o.warp_filter = parse_warp_filter(warp_filter);
  return o;
}

hw::Formats ModelOptions::formats() const {
  const hw::Formats base =
      constraints.empty() ? hw::kDefaultFormats : host::read_constraints(constraints).formats;
  return host::parse_format_overrides(bits, base);
}

hw::PipelineParams ModelOptions::pipeline() const {
  return constraints.empty() ? hw::kDefaultPipeline : host::read_constraints(constraints).pipeline;
}

void SectionOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--sections", sections,
                 "S strips of baseplane rows, each rendered through the whole depth before the "
                 "next (1 to 64), or auto: the fewest whose on-chip memory fits the SRAM budget "
                 "(default constraints/pipeline.json: 1)");
  cmd.add_option("--sram-budget-mbit", sram_budget_mbit,
                 "The on-chip memory --sections auto fits into, Mbit (default "
                 "constraints/pipeline.json: 8)");
}

void SectionOptions::apply(hw::PipelineParams& p) const {
  if (sram_budget_mbit != 0) {
    if (!(sram_budget_mbit >= 0.01 && sram_budget_mbit <= 100000)) {
      throw InputError("--sram-budget-mbit must be in [0.01, 100000]");
    }
    p.sram_budget_mbit = sram_budget_mbit;
  }
  if (sections.empty()) return;
  if (sections == "auto") {
    p.sections = 0;
    return;
  }
  std::size_t used = 0;
  int s = 0;
  try {
    s = std::stoi(sections, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != sections.size() || s < 1 || s > 64) {
    throw InputError("--sections '" + sections + "' must be a whole number in [1, 64] or auto");
  }
  p.sections = s;
}

void write_frame_outputs(const Frame& frame, const std::string& image, const std::string& baseplane,
                         const std::string& json_path, const nlohmann::json& json) {
  std::vector<std::string> written;
  try {
    write_image(image, frame.image);
    written.push_back(image);
    if (!baseplane.empty()) {
      write_image(baseplane, baseplane_image(frame.result.baseplane));
      written.push_back(baseplane);
    }
    if (!json_path.empty()) {
      write_json(json_path, json);
      written.push_back(json_path);
    }
  } catch (...) {
    for (const auto& f : written) std::remove(f.c_str());
    throw;
  }
}

}  // namespace erp::app
