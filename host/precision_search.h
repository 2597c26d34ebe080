#pragma once
// The narrowest bit widths that keep the golden model's image within an error budget of the
// float reference: each format swept alone (the others at their defaults), then all jointly,
// starting from the per-format minima and repaired greedily.

#include <functional>
#include <string>
#include <vector>

#include "erp/formats.h"
#include "reference/frame.h"

namespace erp::host {

struct Budget {
  double min_psnr_db = 45;
  int max_abs = 3;  // 8-bit levels
};

struct Evaluation {
  hw::Formats formats{};
  double psnr_db = 0;
  int max_abs = 0;
  bool meets = false;
};

struct SweepPoint {
  std::string format;
  int bits = 0;
  Evaluation result;
};

struct PrecisionReport {
  Budget budget;
  Evaluation defaults;
  std::vector<SweepPoint> sweep;
  std::vector<std::pair<std::string, int>> narrowest_alone;  // -1: none in range meets
  Evaluation joint;
  int evaluations = 0;
};

using Progress = std::function<void(const std::string& what, int done, int total)>;

// `formats` names the fields to sweep (empty: all). Throws InputError for unknown names.
PrecisionReport search_precision(const Scene& scene, const RenderOptions& options,
                                 const Budget& budget, const std::vector<std::string>& formats,
                                 ThreadPool& pool, const Progress& progress);

}  // namespace erp::host
