// The float reference against frozen frames of itself. Its inner loops are tuned for speed
// (SIMD rows and batches, a different order of the same sums, a vector pow within a few ulp of
// std::pow); that may move a result only by floating-point rounding. Each scene is compared
// with the frame it rendered before that work, stored in tests/data/float_baseline/ (PSNR over
// RGB floats, peak 1.0). Rounding alone measures 155..162 dB on these scenes; the bar is 90 dB,
// well above the 60 dB the float image is allowed to move, so that a 1% change in a shading
// term (about 70 dB) already fails.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "reference/frame.h"

namespace erp {
namespace {

struct BaselineScene {
  const char* file;
  const char* phantom;
  Method method;
  Order order;
  Shading shading;
  std::optional<Vec3> eye, look_at;
  std::optional<double> fov;
};

std::ostream& operator<<(std::ostream& os, const BaselineScene& s) { return os << s.file; }

// Each row is also the `erp render` command that wrote the file (at --size 128x128).
const BaselineScene kScenes[] = {
    // --phantom checker:64
    {"paper_b2f", "checker:64", Method::kEr, Order::kBackToFront, Shading::kPhong, {}, {}, {}},
    // --phantom checker:64 --order f2b
    {"paper_f2b", "checker:64", Method::kEr, Order::kFrontToBack, Shading::kPhong, {}, {}, {}},
    // --phantom checker:64 --shading none
    {"paper_unshaded", "checker:64", Method::kEr, Order::kBackToFront, Shading::kNone, {}, {}, {}},
    // --phantom checker:96 --eye 220,40,48 --look-at 48,48,48 --fov 45
    {"side_x", "checker:96", Method::kEr, Order::kBackToFront, Shading::kPhong, Vec3{220, 40, 48},
     Vec3{48, 48, 48}, 45.0},
    // --phantom checker:96 --eye 40,220,60 --look-at 48,48,48 --fov 45 --order f2b
    {"side_y", "checker:96", Method::kEr, Order::kFrontToBack, Shading::kPhong, Vec3{40, 220, 60},
     Vec3{48, 48, 48}, 45.0},
    // --phantom grid:80 --method under
    {"grid_under", "grid:80", Method::kUnder, Order::kBackToFront, Shading::kPhong, {}, {}, {}},
    // --phantom grid:80 --method over
    {"grid_over", "grid:80", Method::kOver, Order::kBackToFront, Shading::kPhong, {}, {}, {}},
};

std::vector<float> read_rgb(const std::string& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width, height = spec.height;
  if (spec.nchannels != 3) throw std::runtime_error(path + ": expected RGB");
  std::vector<float> rgb(static_cast<std::size_t>(width) * height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb.data())) {
    throw std::runtime_error(path + ": " + in->geterror());
  }
  return rgb;
}

class FloatBaseline : public ::testing::TestWithParam<BaselineScene> {};

TEST_P(FloatBaseline, StaysWithinReassociationOfTheFrozenFrame) {
  const BaselineScene& s = GetParam();
  int width = 0, height = 0;
  const std::vector<float> frozen = read_rgb(
      std::string(ERP_SOURCE_DIR) + "/tests/data/float_baseline/" + s.file + ".exr", width, height);
  SceneRequest req;
  req.phantom = s.phantom;
  req.width = width, req.height = height;
  req.eye = s.eye, req.look_at = s.look_at, req.fov_deg = s.fov;
  const Scene scene = load_scene(req);
  RenderOptions options;
  options.method = s.method, options.order = s.order, options.shading = s.shading;
  ThreadPool pool(2);
  const Frame frame = render_frame(scene, options, pool);
  ASSERT_EQ(frame.image.width, width);
  ASSERT_EQ(frame.image.height, height);

  double sum_squared = 0, peak = 0;
  for (std::size_t p = 0; p < frozen.size() / 3; ++p) {
    for (int c = 0; c < 3; ++c) {
      const double d = double(frame.image.rgba[p * 4 + c]) - frozen[p * 3 + c];
      sum_squared += d * d;
      peak = std::max(peak, std::fabs(d));
    }
  }
  const double mse = sum_squared / double(frozen.size());
  const double psnr =
      mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(1.0 / mse);
  RecordProperty("psnr_db", std::to_string(psnr));
  EXPECT_GE(psnr, 90.0) << "max |difference| " << peak;
}

INSTANTIATE_TEST_SUITE_P(Scenes, FloatBaseline, ::testing::ValuesIn(kScenes),
                         [](const auto& info) { return std::string(info.param.file); });

}  // namespace
}  // namespace erp
