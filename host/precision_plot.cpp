#include "host/precision_plot.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "reference/image.h"

namespace erp::host {
namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr int kPanelW = 420, kPanelH = 300, kColumns = 3;
constexpr double kTopDb = 100;  // identical images (infinite PSNR) sit on the top edge

void text(OIIO::ImageBuf& img, int x, int y, const std::string& s, int size, const float* colour) {
  // A missing font only costs the labels; the curves still say what they say.
  OIIO::ImageBufAlgo::render_text(img, x, y, s, size, kFont, {colour, 3});
}

}  // namespace

void write_precision_plot(const PrecisionReport& report, const std::string& path) {
  std::map<std::string, std::vector<const SweepPoint*>> by_format;
  std::vector<std::string> order;
  for (const SweepPoint& p : report.sweep) {
    if (!by_format.count(p.format)) order.push_back(p.format);
    by_format[p.format].push_back(&p);
  }
  const int panels = std::max<int>(1, static_cast<int>(order.size()));
  const int rows = (panels + kColumns - 1) / kColumns;
  OIIO::ImageBuf img(
      OIIO::ImageSpec(kPanelW * kColumns, kPanelH * rows + 40, 3, OIIO::TypeDesc::FLOAT));
  const float white[3] = {1, 1, 1}, black[3] = {0, 0, 0}, grey[3] = {0.6f, 0.6f, 0.6f},
              green[3] = {0.1f, 0.6f, 0.2f}, red[3] = {0.85f, 0.15f, 0.1f},
              blue[3] = {0.1f, 0.3f, 0.9f};
  OIIO::ImageBufAlgo::fill(img, {white, 3});
  char title[200];
  std::snprintf(
      title, sizeof title,
      "fixed vs float: PSNR (dB) against width; budget PSNR >= %.1f dB and max error <= %d/255",
      report.budget.min_psnr_db, report.budget.max_abs);
  text(img, 12, 26, title, 18, black);

  for (int p = 0; p < static_cast<int>(order.size()); ++p) {
    const auto& points = by_format[order[p]];
    const int ox = (p % kColumns) * kPanelW, oy = 40 + (p / kColumns) * kPanelH;
    const int left = ox + 50, right = ox + kPanelW - 15, top = oy + 30, bottom = oy + kPanelH - 40;
    const int lo = points.front()->bits, hi = std::max(points.back()->bits, lo + 1);
    auto px = [&](int bits) { return left + (right - left) * (bits - lo) / (hi - lo); };
    auto py = [&](double db) {
      const double v = std::clamp(std::isfinite(db) ? db : kTopDb, 0.0, kTopDb);
      return bottom - static_cast<int>((bottom - top) * v / kTopDb);
    };
    OIIO::ImageBufAlgo::render_box(img, left, top, right, bottom, {black, 3});
    for (int db = 20; db < kTopDb; db += 20) {
      text(img, ox + 14, py(db) + 5, std::to_string(db), 12, grey);
    }
    OIIO::ImageBufAlgo::render_line(img, left, py(report.budget.min_psnr_db), right,
                                    py(report.budget.min_psnr_db), {grey, 3});
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      OIIO::ImageBufAlgo::render_line(img, px(points[i]->bits), py(points[i]->result.psnr_db),
                                      px(points[i + 1]->bits), py(points[i + 1]->result.psnr_db),
                                      {black, 3});
    }
    for (const SweepPoint* s : points) {
      const int x = px(s->bits), y = py(s->result.psnr_db);
      OIIO::ImageBufAlgo::render_box(img, x - 3, y - 3, x + 3, y + 3,
                                     {s->result.meets ? green : red, 3}, true);
      const int step = (hi - lo) > 16 ? 4 : ((hi - lo) > 8 ? 2 : 1);
      if ((s->bits - lo) % step == 0)
        text(img, x - 6, bottom + 16, std::to_string(s->bits), 11, black);
    }
    const int joint = report.joint.formats.*([&] {
                        for (const hw::FormatField& f : hw::kFormatFields) {
                          if (order[p] == f.name) return f.member;
                        }
                        return hw::kFormatFields[0].member;
                      }());
    if (joint >= lo && joint <= hi) {
      OIIO::ImageBufAlgo::render_line(img, px(joint), top, px(joint), bottom, {blue, 3});
    }
    std::string label = order[p];
    for (const auto& [name, bits] : report.narrowest_alone) {
      if (name == order[p]) {
        label += "  alone " + (bits < 0 ? std::string("none") : std::to_string(bits)) + ", joint " +
                 std::to_string(joint);
      }
    }
    text(img, left, oy + 20, label, 15, black);
    text(img, (left + right) / 2 - 10, bottom + 34, "bits", 12, grey);
  }

  Image out(img.spec().width, img.spec().height);
  std::vector<float> rgb(static_cast<std::size_t>(out.width) * out.height * 3);
  img.get_pixels(img.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
  for (std::size_t i = 0; i < rgb.size() / 3; ++i) {
    for (int c = 0; c < 3; ++c) out.rgba[i * 4 + c] = rgb[i * 3 + c];
    out.rgba[i * 4 + 3] = 1;
  }
  write_image(path, out);
}

}  // namespace erp::host
