#include "host/precision_search.h"

#include <algorithm>

#include "host/golden_frame.h"
#include "host/registers.h"
#include "reference/error.h"

namespace erp::host {
namespace {

const hw::FormatField& field_named(const std::string& name) {
  for (const hw::FormatField& f : hw::kFormatFields) {
    if (name == f.name) return f;
  }
  throw InputError("unknown format '" + name + "'");
}

bool valid(const hw::Formats& f) {
  try {
    check_formats(f);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// Sweep range: the format's whole range, capped a little above its default (wider only costs).
int sweep_top(const hw::FormatField& f) {
  return std::min(f.max, hw::kDefaultFormats.*(f.member) + 4);
}

class Evaluator {
 public:
  Evaluator(const Scene& scene, const RenderOptions& options, const Budget& budget,
            ThreadPool& pool)
      : scene_(scene),
        options_(options),
        budget_(budget),
        pool_(pool),
        reference_(render_frame(scene, options, pool)) {}

  Evaluation operator()(const hw::Formats& formats) {
    ++count_;
    const GoldenFrame g = render_golden_frame(scene_, options_, formats, pool_);
    const ImageDifference d = compare_rgb8(g.frame.image, reference_.image);
    return {formats, d.psnr_db, d.max_abs,
            d.psnr_db >= budget_.min_psnr_db && d.max_abs <= budget_.max_abs};
  }
  int count() const { return count_; }

 private:
  const Scene& scene_;
  const RenderOptions& options_;
  const Budget& budget_;
  ThreadPool& pool_;
  Frame reference_;
  int count_ = 0;
};

}  // namespace

PrecisionReport search_precision(const Scene& scene, const RenderOptions& options,
                                 const Budget& budget, const std::vector<std::string>& names,
                                 ThreadPool& pool, const Progress& progress) {
  std::vector<const hw::FormatField*> fields;
  for (const hw::FormatField& f : hw::kFormatFields) {
    if (names.empty() || std::find(names.begin(), names.end(), f.name) != names.end()) {
      fields.push_back(&f);
    }
  }
  for (const std::string& n : names) field_named(n);
  int total = 1;
  for (const hw::FormatField* f : fields) total += sweep_top(*f) - f->min + 1;

  PrecisionReport report;
  report.budget = budget;
  Evaluator evaluate(scene, options, budget, pool);
  report.defaults = evaluate(hw::kDefaultFormats);
  int done = 1;
  progress("defaults", done, total);

  hw::Formats start = hw::kDefaultFormats;
  for (const hw::FormatField* f : fields) {
    int narrowest = -1;
    for (int bits = f->min; bits <= sweep_top(*f); ++bits) {
      hw::Formats trial = hw::kDefaultFormats;
      trial.*(f->member) = bits;
      progress(f->name, ++done, total);
      if (!valid(trial)) continue;
      const Evaluation e = evaluate(trial);
      report.sweep.push_back({f->name, bits, e});
      if (e.meets && narrowest < 0) narrowest = bits;
    }
    report.narrowest_alone.emplace_back(f->name, narrowest);
    if (narrowest > 0) start.*(f->member) = narrowest;
  }

  // Jointly: the per-format minima together usually miss the budget (errors add); widen the
  // format whose extra bit helps most until it is met, then narrow any that can still give one.
  Evaluation joint = valid(start) ? evaluate(start) : report.defaults;
  for (int round = 0; !joint.meets && round < 64; ++round) {
    Evaluation best = joint;
    bool found = false;
    for (const hw::FormatField* f : fields) {
      hw::Formats trial = joint.formats;
      if (trial.*(f->member) >= f->max) continue;
      trial.*(f->member) += 1;
      if (!valid(trial)) continue;
      const Evaluation e = evaluate(trial);
      progress("joint: widen " + std::string(f->name), done, total);
      const bool better =
          e.meets > best.meets ||
          (e.meets == best.meets && e.psnr_db - e.max_abs > best.psnr_db - best.max_abs);
      if (!found || better) best = e, found = true;
    }
    if (!found) break;
    joint = best;
  }
  if (joint.meets) {
    for (const hw::FormatField* f : fields) {
      while (joint.formats.*(f->member) > f->min) {
        hw::Formats trial = joint.formats;
        trial.*(f->member) -= 1;
        if (!valid(trial)) break;
        const Evaluation e = evaluate(trial);
        progress("joint: narrow " + std::string(f->name), done, total);
        if (!e.meets) break;
        joint = e;
      }
    }
  }
  report.joint = joint;
  report.evaluations = evaluate.count();
  return report;
}

}  // namespace erp::host
