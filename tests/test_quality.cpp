// Image quality against a ground truth (reference/ground_truth.h): ER, undersampling and
// oversampling each measured against the image-order caster at 2 rays per voxel on every
// slice, on the paper's scenes at 128^3 with the image plane on the front face at 2 pixels per
// voxel. The table these tests print is the README's quality table at 128^3.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "reference/frame.h"
#include "reference/ground_truth.h"

namespace erp {
namespace {

// A scene of the table and its measured distances to the truth (PSNR dB and largest 8-bit
// difference), held to within 0.3 dB and 3 levels so that drift shows.
struct QualityScene {
  const char* name;
  const char* phantom;
  // 0: eye (N/2, N/2, -N/4), 127 degrees; 1: eye (N/2, N/2, -N/2), 90 degrees, both at 2N x 2N;
  // 2: a volume file's default view (anterior, one volume size in front, 60 degrees), 256 x 256.
  int view;
  double er_db, under_db, over_db;
  int er_max, under_max, over_max;
};

std::ostream& operator<<(std::ostream& os, const QualityScene& s) { return os << s.name; }

Scene make_scene(const QualityScene& q) {
  SceneRequest req;
  (q.view == 2 ? req.volume_path : req.phantom) = q.phantom;
  Scene scene = load_scene(req);
  if (q.view == 2) {
    scene.view.width = scene.view.height = 256;
    return scene;
  }
  const int n = scene.volume.dims[0];
  scene.view.width = scene.view.height = 2 * n;
  if (q.view == 1) {
    scene.view.eye = Vec3{0.5 * n, 0.5 * n, -0.5 * n};
    scene.view.look_at = Vec3{0.5 * n, 0.5 * n, 0.5 * n};
    scene.view.fov_deg = 90;
  }
  return scene;
}

struct Distances {
  ImageDifference er, under, over;
};

Distances measure(const QualityScene& q) {
  const Scene scene = make_scene(q);
  ThreadPool pool(2);
  const GroundTruth truth = render_ground_truth(scene, GroundTruthOptions{}, pool);
  Distances d;
  RenderOptions options;
  for (Method m : {Method::kEr, Method::kUnder, Method::kOver}) {
    options.method = m;
    const ImageDifference diff =
        compare_rgb8(render_frame(scene, options, pool).image, truth.image);
    (m == Method::kEr ? d.er : m == Method::kUnder ? d.under : d.over) = diff;
  }
  std::printf(
      "%-16s K=%d  ER %5.1f dB max %3d grey %5.1f | under %5.1f dB max %3d grey %5.1f | "
      "over %5.1f dB max %3d grey %5.1f\n",
      q.name, truth.rays_per_pixel, d.er.psnr_db, d.er.max_abs, d.er.max_grey, d.under.psnr_db,
      d.under.max_abs, d.under.max_grey, d.over.psnr_db, d.over.max_abs, d.over.max_grey);
  return d;
}

class Quality : public ::testing::TestWithParam<QualityScene> {};

// The contract: ER clearly closer to the truth than undersampling, and within a stated margin
// of oversampling, which takes more than twice its samples. Then the table itself.
constexpr double kErAheadOfUnderDb = 3.0, kErBehindOverDb = 7.5;

TEST_P(Quality, ErIsCloserThanUndersamplingAndNearOversampling) {
  const QualityScene& q = GetParam();
  const Distances d = measure(q);
  EXPECT_GT(d.er.psnr_db, d.under.psnr_db + kErAheadOfUnderDb);
  EXPECT_GT(d.er.psnr_db, d.over.psnr_db - kErBehindOverDb);
  EXPECT_NEAR(d.er.psnr_db, q.er_db, 0.3);
  EXPECT_NEAR(d.under.psnr_db, q.under_db, 0.3);
  EXPECT_NEAR(d.over.psnr_db, q.over_db, 0.3);
  EXPECT_NEAR(d.er.max_abs, q.er_max, 3);
  EXPECT_NEAR(d.under.max_abs, q.under_max, 3);
  EXPECT_NEAR(d.over.max_abs, q.over_max, 3);
}

const QualityScene kScenes[] = {
    {"checker5_view127", "checker:128", 0, 22.9, 18.3, 29.8, 155, 229, 96},
    {"checker5_view90", "checker:128", 1, 22.2, 17.8, 27.0, 156, 231, 119},
    {"checker3_view127", "checker:128:3", 0, 22.8, 17.9, 29.1, 170, 220, 96},
    {"checker3_view90", "checker:128:3", 1, 20.8, 17.2, 26.3, 167, 212, 118},
    {"grid_view127", "grid:128", 0, 24.3, 19.9, 29.0, 161, 205, 108},
    {"colin27", "/usr/share/mricron/templates/ch2.nii.gz", 2, 47.7, 42.2, 47.7, 33, 60, 33},
    // The paper's own size, 256^3 at 512 x 512.
    {"checker5_view127_256", "checker:256", 0, 23.5, 18.3, 29.5, 186, 243, 86},
    {"checker5_view90_256", "checker:256", 1, 22.1, 17.7, 26.9, 160, 227, 127},
    {"checker3_view127_256", "checker:256:3", 0, 23.6, 17.8, 28.8, 167, 229, 102},
    {"checker3_view90_256", "checker:256:3", 1, 20.7, 16.4, 25.3, 200, 245, 119},
};
INSTANTIATE_TEST_SUITE_P(Scenes, Quality, ::testing::ValuesIn(kScenes),
                         [](const auto& info) { return std::string(info.param.name); });

// The truth is converged: twice the rays per pixel in each direction moves it far less than
// the methods differ from it (measured 40.2 dB on this scene).
TEST(GroundTruth, DefaultRaysPerPixelAreConverged) {
  const Scene scene = make_scene(kScenes[0]);
  ThreadPool pool(2);
  const GroundTruth base = render_ground_truth(scene, GroundTruthOptions{}, pool);
  EXPECT_EQ(base.rays_per_pixel, 5);  // 2 rays per voxel at the rear slice: 2.5 voxels a pixel
  GroundTruthOptions dense;
  dense.rays_per_pixel = 2 * base.rays_per_pixel;
  const GroundTruth fine = render_ground_truth(scene, dense, pool);
  EXPECT_GT(compare_rgb8(base.image, fine.image).psnr_db, 39.0);
  EXPECT_EQ(fine.rays, 4 * base.rays);
}

// The default filter between baseplane and image, chosen by this study. On the checker scenes
// the footprint-widened tent is within 0.05 dB of the best for ER and ahead by 1.2 to 4.0 dB
// for oversampling, whose baseplane is denser than the image. On the line grid the Gaussian is
// ahead for ER (measured 0.50 dB; held below 0.6 dB, so the exception the README states stays
// the size it is) and the tent still ahead for oversampling (0.21 dB over the Gaussian).
TEST(Quality, FootprintTentIsTheBestWarpFilter) {
  for (const QualityScene& q : kScenes) {
    // The study of the README: the phantoms at 128^3.
    if (q.view == 2 || std::string(q.name).find("_256") != std::string::npos) continue;
    const Scene scene = make_scene(q);
    ThreadPool pool(2);
    const GroundTruth truth = render_ground_truth(scene, GroundTruthOptions{}, pool);
    const bool grid = std::string(q.phantom).rfind("grid", 0) == 0;
    for (Method m : {Method::kEr, Method::kOver}) {
      double psnr[3];
      int f = 0;
      for (WarpFilter filter :
           {WarpFilter::kFootprintTent, WarpFilter::kBilinear, WarpFilter::kGaussian}) {
        RenderOptions options;
        options.method = m, options.warp_filter = filter;
        psnr[f++] = compare_rgb8(render_frame(scene, options, pool).image, truth.image).psnr_db;
      }
      std::printf("%-16s %-5s footprint %.2f bilinear %.2f gaussian %.2f dB\n", q.name,
                  method_name(m).c_str(), psnr[0], psnr[1], psnr[2]);
      const bool over = m == Method::kOver;
      const double margin = grid ? (over ? 0.0 : -0.6) : (over ? 1.0 : -0.05);
      EXPECT_GT(psnr[0], psnr[1] + margin) << q.name << " " << method_name(m) << " bilinear";
      EXPECT_GT(psnr[0], psnr[2] + margin) << q.name << " " << method_name(m) << " gaussian";
    }
  }
}

// Written apart from the plan, the caster must still agree with it on the scene's geometry:
// the same major axis and direction, and samples on exactly the slices the plan samples.
TEST(GroundTruth, AgreesWithThePlanOnAxisAndSlices) {
  for (const QualityScene& q : kScenes) {
    const Scene scene = make_scene(q);
    ThreadPool pool(2);
    GroundTruthOptions one;
    one.rays_per_pixel = 1;
    const GroundTruth truth = render_ground_truth(scene, one, pool);
    const Frame er = render_frame(scene, RenderOptions{}, pool);
    const std::string axis = er.result.plan.frame.major_axis_name();
    EXPECT_EQ(std::string(1, "xyz"[truth.major_axis]), axis.substr(1)) << q.name;
    EXPECT_EQ(truth.increasing, axis[0] == '+') << q.name;
    std::vector<bool> planned(truth.samples_per_slice.size(), false);
    for (const SliceStat& s : er.result.slices) planned[s.z] = s.samples > 0;
    for (std::size_t k = 0; k < planned.size(); ++k) {
      EXPECT_EQ(truth.samples_per_slice[k] > 0, planned[k]) << q.name << " slice " << k;
    }
  }
}

}  // namespace
}  // namespace erp
