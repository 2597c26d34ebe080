#include "reference/transfer_function.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "reference/error.h"
#include "reference/phantom.h"

namespace erp {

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
  alpha_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) alpha_[i] = table_[i].a;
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
