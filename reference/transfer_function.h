#pragma once

#include <array>
#include <string>
#include <vector>

namespace erp {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
};

// A 1D transfer function: normalised intensity [0,1] -> colour and opacity, piecewise linear
// between control points. Opacity is per slice step (as in Cube-4 style slice-order hardware:
// no per-ray obliquity correction).
class TransferFunction {
 public:
  struct Point {
    double value;
    Rgba rgba;
  };
  static constexpr int kTableSize = 4096;  // the VolumePro 500 RGBA table size

  explicit TransferFunction(std::vector<Point> points);

  // Preset names: "checker" (the paper's phantom), "ct", "mri". A JSON file holds
  // {"points": [{"value": v, "rgba": [r, g, b, a]}, ...]}, values in [0,1], ascending.
  static TransferFunction from_spec(const std::string& name_or_file);

  // Linear interpolation in a kTableSize-entry table: the same table a hardware LUT holds.
  Rgba lookup(float v) const {
    const float f = v * (kTableSize - 1);
    int i = static_cast<int>(f);
    i = i < 0 ? 0 : (i > kTableSize - 2 ? kTableSize - 2 : i);
    const float t = f - static_cast<float>(i);
    const Rgba& p = table_[i];
    const Rgba& q = table_[i + 1];
    return {p.r + t * (q.r - p.r), p.g + t * (q.g - p.g), p.b + t * (q.b - p.b),
            p.a + t * (q.a - p.a)};
  }
  const std::vector<Point>& points() const { return points_; }
  const std::vector<Rgba>& table() const { return table_; }
  // Where lookup() can give opacity > 0, as ranges of f = v * (kTableSize - 1): a sample is
  // transparent unless lo[k] <= f < hi[k] for some k. Exact per table cell (cell i is live when
  // either of its entries is), with cells merged across the smallest gaps when there are more
  // runs than kMaxLiveRanges, which only adds transparent samples to the live ones.
  static constexpr int kMaxLiveRanges = 4;
  struct LiveRanges {
    int count = 0;
    std::array<float, kMaxLiveRanges> lo{}, hi{};
  };
  const LiveRanges& live_ranges() const { return live_; }

 private:
  std::vector<Point> points_;
  std::vector<Rgba> table_;
  LiveRanges live_;
};

}  // namespace erp
