#include "reference/transfer_function.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>

#include "reference/error.h"
#include "reference/phantom.h"

namespace erp {
namespace {

TransferFunction::LiveRanges live_ranges_of(const std::vector<Rgba>& table) {
  constexpr int kCells = TransferFunction::kTableSize - 1;
  // Runs of live cells [first, last]; lookup() clamps its cell index, so the first cell also
  // holds every f below it and the last every f above it.
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i < kCells; ++i) {
    if (!(table[i].a > 0 || table[i + 1].a > 0)) continue;
    if (!runs.empty() && runs.back().second == i - 1) {
      runs.back().second = i;
    } else {
      runs.push_back({i, i});
    }
  }
  while (runs.size() > TransferFunction::kMaxLiveRanges) {
    std::size_t narrowest = 0;
    for (std::size_t k = 1; k + 1 < runs.size(); ++k) {
      if (runs[k + 1].first - runs[k].second < runs[narrowest + 1].first - runs[narrowest].second)
        narrowest = k;
    }
    runs[narrowest].second = runs[narrowest + 1].second;
    runs.erase(runs.begin() + static_cast<long>(narrowest) + 1);
  }
  TransferFunction::LiveRanges live;
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  for (const auto& [first, last] : runs) {
    live.lo[live.count] = first == 0 ? -kInfinity : static_cast<float>(first);
    live.hi[live.count] = last == kCells - 1 ? kInfinity : static_cast<float>(last + 1);
    ++live.count;
  }
  return live;
}

}  // namespace

TransferFunction::TransferFunction(std::vector<Point> points) : points_(std::move(points)) {
  if (points_.empty()) throw InputError("transfer function has no control points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Point& p = points_[i];
    if (!(p.value >= 0 && p.value <= 1)) {
      throw InputError("transfer function point value " + std::to_string(p.value) +
                       " is outside [0, 1]");
    }
    if (i > 0 && p.value < points_[i - 1].value) {
      throw InputError("transfer function point values must ascend");
    }
    for (float c : {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}) {
      if (!(c >= 0 && c <= 1)) {
        throw InputError("transfer function colour or opacity " + std::to_string(c) +
                         " is outside [0, 1]");
      }
    }
  }
  table_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    const double v = static_cast<double>(i) / (kTableSize - 1);
    auto upper = std::upper_bound(points_.begin(), points_.end(), v,
                                  [](double x, const Point& p) { return x < p.value; });
    if (upper == points_.begin()) {
      table_[i] = points_.front().rgba;
    } else if (upper == points_.end()) {
      table_[i] = points_.back().rgba;
    } else {
      const Point& a = *(upper - 1);
      const Point& b = *upper;
      const double t = b.value > a.value ? (v - a.value) / (b.value - a.value) : 1.0;
      auto mix = [t](float x, float y) { return static_cast<float>(x + t * (y - x)); };
      table_[i] = {mix(a.rgba.r, b.rgba.r), mix(a.rgba.g, b.rgba.g), mix(a.rgba.b, b.rgba.b),
                   mix(a.rgba.a, b.rgba.a)};
    }
  }
  live_ = live_ranges_of(table_);
}

TransferFunction TransferFunction::from_spec(const std::string& spec) {
  using P = Point;
  if (spec == "checker") {
    // Keyed on the phantom's stored values: floor cubes blue, wall cubes white, both opaque.
    const double floor = kPhantomFloorValue / 255.0, wall = kPhantomWallValue / 255.0;
    const double mid = 0.5 * (floor + wall);
    return TransferFunction({P{0.0, {0, 0, 0, 0}}, P{0.6 * floor, {0.1f, 0.2f, 0.9f, 0}},
                             P{0.9 * floor, {0.1f, 0.2f, 0.9f, 1}},
                             P{mid - 0.05, {0.1f, 0.2f, 0.9f, 1}}, P{mid + 0.05, {1, 1, 1, 1}},
                             P{1.0, {1, 1, 1, 1}}});
  }
  if (spec == "ct") {
    // Soft tissue faint and warm, bone opaque and white (for a window around -1000..2000 HU).
    return TransferFunction(
        {P{0.0, {0, 0, 0, 0}}, P{0.30, {0.8f, 0.4f, 0.3f, 0}}, P{0.38, {0.9f, 0.55f, 0.45f, 0.04f}},
         P{0.50, {0.95f, 0.9f, 0.8f, 0.3f}}, P{0.65, {1, 1, 0.95f, 0.9f}}, P{1.0, {1, 1, 1, 1}}});
  }
  if (spec == "mri") {
    // T1 brain (e.g. Colin27): background clear, grey and white matter as a translucent shell.
    return TransferFunction({P{0.0, {0, 0, 0, 0}}, P{0.16, {0.9f, 0.7f, 0.6f, 0}},
                             P{0.30, {0.95f, 0.8f, 0.7f, 0.15f}}, P{0.45, {1, 0.95f, 0.9f, 0.6f}},
                             P{1.0, {1, 1, 1, 0.9f}}});
  }
  std::ifstream file(spec);
  if (!file) {
    throw InputError("transfer function '" + spec +
                     "' is neither a preset (checker, ct, mri) nor a readable file");
  }
  std::vector<Point> points;
  try {
    const auto json = nlohmann::json::parse(file);
    for (const auto& p : json.at("points")) {
      const auto& c = p.at("rgba");
      if (c.size() != 4) throw InputError("rgba needs 4 numbers");
      points.push_back(
          {p.at("value").get<double>(),
           {c[0].get<float>(), c[1].get<float>(), c[2].get<float>(), c[3].get<float>()}});
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("transfer function '" + spec +
                     "' is not valid JSON control points: " + e.what());
  } catch (const InputError& e) {
    throw InputError("transfer function '" + spec + "': " + e.what());
  }
  return TransferFunction(std::move(points));
}

}  // namespace erp
