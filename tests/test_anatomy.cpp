// Anatomical views: a file's recorded orientation places the default eye in front of the
// patient, superior up, whichever way the voxels are stored; --view picks the other sides.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "reference/anatomy.h"
#include "reference/error.h"
#include "reference/frame.h"
#include "reference/phantom.h"
#include "reference/scene.h"
#include "reference/thread_pool.h"
#include "reference/volume_io.h"

namespace erp {
namespace {

namespace fs = std::filesystem;

// A head-sized box in RAS index order (x to the patient's right, y anterior, z superior), with
// a nose on its anterior face, an ear on its left side only and a cap on top, so every view and
// every mirror shows.
constexpr std::array<int, 3> kDims{30, 26, 22};
constexpr std::array<double, 3> kSpacing{1.0, 1.25, 1.5};
constexpr double kLargestExtent = 21 * 1.5;  // z: (22 - 1) voxels of 1.5

int patient_code(int x, int y, int z) {
  const bool head = x >= 6 && x < 24 && y >= 5 && y < 21 && z >= 4 && z < 18;
  const bool nose = x >= 13 && x < 17 && y >= 21 && y < 25 && z >= 8 && z < 12;
  const bool left_ear = x >= 0 && x < 6 && y >= 8 && y < 18 && z >= 7 && z < 16;
  const bool cap = x >= 10 && x < 20 && y >= 9 && y < 17 && z >= 18 && z < 21;
  if (nose || left_ear || cap) return 250;
  return head ? 140 : 0;
}

// The patient stored with index (i, j, k) holding patient voxel `to_ras(i, j, k)`, and an
// orientation whose columns are `columns` (each a RAS step per index step).
Volume stored(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
              const std::function<std::array<int, 3>(int, int, int)>& to_ras,
              const std::array<Vec3, 3>& columns) {
  Volume v;
  v.dims = dims;
  v.spacing = spacing;
  v.allocate(VoxelType::kUint8);
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const auto p = to_ras(i, j, k);
        v.set_code(v.index(i, j, k), patient_code(p[0], p[1], p[2]));
      }
    }
  }
  v.orientation = Orientation{columns, "sform"};
  return v;
}

Volume as_ras() {
  return stored(kDims, kSpacing,
                [](int i, int j, int k) {
                  return std::array<int, 3>{i, j, k};
                },
                {Vec3{kSpacing[0], 0, 0}, Vec3{0, kSpacing[1], 0}, Vec3{0, 0, kSpacing[2]}});
}

// Stored right to left (LAS, as FSL's templates are): a mirror of the index frame.
Volume as_las() {
  return stored(kDims, kSpacing,
                [](int i, int j, int k) {
                  return std::array<int, 3>{kDims[0] - 1 - i, j, k};
                },
                {Vec3{-kSpacing[0], 0, 0}, Vec3{0, kSpacing[1], 0}, Vec3{0, 0, kSpacing[2]}});
}

// Index axes permuted: i runs anterior, j right, k superior.
Volume as_permuted() {
  return stored({kDims[1], kDims[0], kDims[2]}, {kSpacing[1], kSpacing[0], kSpacing[2]},
                [](int i, int j, int k) {
                  return std::array<int, 3>{j, i, k};
                },
                {Vec3{0, kSpacing[1], 0}, Vec3{kSpacing[0], 0, 0}, Vec3{0, 0, kSpacing[2]}});
}

class Anatomy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("erp_anatomy_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static Scene scene_of(const std::string& file, std::optional<Side> side = std::nullopt) {
    SceneRequest request;
    request.volume_path = file;
    request.side = side;
    request.width = request.height = 96;
    return load_scene(request);
  }
  static Image render(const Scene& scene) {
    ThreadPool pool(1);
    return render_frame(scene, RenderOptions{}, pool).image;
  }

  fs::path dir_;
};

// How far right of the image's centre its red lies, in pixels (the centroid of red's columns).
double red_offset(const Image& image) {
  double sum = 0, moment = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      sum += image.pixel(x, y)[0];
      moment += (x + 0.5 - 0.5 * image.width) * image.pixel(x, y)[0];
    }
  }
  return moment / sum;
}

TEST_F(Anatomy, LoadersKeepTheOrientation) {
  const Volume ras = as_las();
  save_nifti(ras, path("las.nii"), VoxelType::kUint8);
  save_nrrd(ras, path("las.nrrd"), VoxelType::kUint8, false);
  for (const std::string& file : {path("las.nii"), path("las.nrrd")}) {
    const Volume back = load_volume(file);
    ASSERT_TRUE(back.orientation) << file;
    for (int a = 0; a < 3; ++a) {
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(back.orientation->ras_per_index[a][r], ras.orientation->ras_per_index[a][r],
                    1e-6)
            << file << " axis " << a;
      }
      EXPECT_NEAR(back.spacing[a], kSpacing[a], 1e-6) << file;
    }
  }
  EXPECT_EQ(load_volume(path("las.nii")).orientation->source, "sform");
  EXPECT_EQ(load_volume(path("las.nrrd")).orientation->source, "space directions");
}

// A NIfTI-1 file of 2x2x2 zeros, written field by field: its qform a rotation by the
// quaternion (b, c, d), its sform the matrix with these columns where `sform` is set.
void write_nifti(const std::string& file, int qform_code, std::array<float, 3> quatern,
                 std::optional<std::array<Vec3, 3>> sform) {
  std::array<char, 352> header{};
  const auto put = [&](std::size_t at, auto value) {
    std::memcpy(header.data() + at, &value, sizeof value);
  };
  put(0, std::int32_t{348});
  const std::int16_t dim[8] = {3, 2, 2, 2, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(40 + 2 * i, dim[i]);
  put(70, std::int16_t{2});  // DT_UINT8
  put(72, std::int16_t{8});
  const float pixdim[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(76 + 4 * i, pixdim[i]);
  put(108, 352.0f);
  put(252, static_cast<std::int16_t>(qform_code));
  put(254, static_cast<std::int16_t>(sform ? 1 : 0));
  for (int i = 0; i < 3; ++i) put(256 + 4 * i, quatern[i]);
  if (sform) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) put(280 + 16 * r + 4 * c, static_cast<float>((*sform)[c][r]));
    }
  }
  std::memcpy(header.data() + 344, "n+1", 4);
  std::ofstream out(file, std::ios::binary);
  out.write(header.data(), header.size());
  out.write(std::string(8, '\0').data(), 8);
}

TEST_F(Anatomy, TheSformComesFirstThenTheQform) {
  // The quaternion (0, 0, 1): a half turn about z, so x runs left and y posterior.
  write_nifti(path("qform.nii"), 1, {0, 0, 1}, std::nullopt);
  write_nifti(path("both.nii"), 1, {0, 0, 1},
              std::array<Vec3, 3>{Vec3{0, 1, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}});
  write_nifti(path("neither.nii"), 0, {0, 0, 1}, std::nullopt);
  const Volume q = load_volume(path("qform.nii"));
  ASSERT_TRUE(q.orientation);
  EXPECT_EQ(q.orientation->source, "qform");
  EXPECT_NEAR(q.orientation->ras_per_index[0].x, -1, 1e-6);
  EXPECT_NEAR(q.orientation->ras_per_index[1].y, -1, 1e-6);
  const Volume b = load_volume(path("both.nii"));
  ASSERT_TRUE(b.orientation);
  EXPECT_EQ(b.orientation->source, "sform");
  EXPECT_NEAR(b.orientation->ras_per_index[0].y, 1, 1e-6);
  EXPECT_FALSE(load_volume(path("neither.nii")).orientation);
}

TEST_F(Anatomy, NrrdSpacesAreTurnedIntoRas) {
  const auto write_nhdr = [&](const std::string& name, const std::string& space) {
    std::ofstream(path(name + ".raw"), std::ios::binary) << std::string(8, '\0');
    std::ofstream(path(name + ".nhdr"))
        << "NRRD0004\ntype: uchar\ndimension: 3\nspace: " << space
        << "\nsizes: 2 2 2\nspace directions: (0.5,0,0) (0,2,0) (0,0,3)\nencoding: raw\n"
        << "data file: " << name << ".raw\n";
  };
  write_nhdr("lps", "left-posterior-superior");
  write_nhdr("scanner", "scanner-xyz");
  const Volume lps = load_volume(path("lps.nhdr"));
  ASSERT_TRUE(lps.orientation);
  EXPECT_EQ(lps.orientation->ras_per_index[0].x, -0.5);
  EXPECT_EQ(lps.orientation->ras_per_index[1].y, -2);
  EXPECT_EQ(lps.orientation->ras_per_index[2].z, 3);
  EXPECT_EQ(lps.spacing[1], 2);
  EXPECT_FALSE(load_volume(path("scanner.nhdr")).orientation) << "not a patient space";
}

TEST_F(Anatomy, ThreeStoragesGiveOneAnteriorImage) {
  save_nifti(as_ras(), path("ras.nii"), VoxelType::kUint8);
  save_nifti(as_las(), path("las.nii"), VoxelType::kUint8);
  save_nifti(as_permuted(), path("permuted.nii"), VoxelType::kUint8);
  const Scene ras = scene_of(path("ras.nii"));
  EXPECT_TRUE(ras.view_note.empty()) << ras.view_note;
  const Image truth = render(ras);
  // Facing the patient, their left ear is on the image's right; the head is centred.
  std::printf("red lies %.2f pixels right of the centre\n", red_offset(truth));
  EXPECT_GT(red_offset(truth), 2);
  for (const char* name : {"las.nii", "permuted.nii"}) {
    const Scene scene = scene_of(path(name));
    EXPECT_TRUE(scene.view_note.empty()) << name;
    EXPECT_TRUE(scene.view.mirrored) << name << ": a mirror of the RAS index frame";
    const ImageDifference d = compare_rgb8(truth, render(scene));
    std::printf("%s against RAS storage: %.1f dB, largest difference %d/255\n", name, d.psnr_db,
                d.max_abs);
    EXPECT_EQ(d.max_abs, 0) << name;
  }
}

TEST_F(Anatomy, EverySideLooksFromThatSideWithSuperiorUp) {
  save_nifti(as_permuted(), path("permuted.nii"), VoxelType::kUint8);
  // In the permuted storage, index x runs anterior, y to the right, z superior.
  const struct {
    Side side;
    Vec3 toward_eye, up;
  } expected[] = {
      {Side::kAnterior, {1, 0, 0}, {0, 0, 1}}, {Side::kPosterior, {-1, 0, 0}, {0, 0, 1}},
      {Side::kLeft, {0, -1, 0}, {0, 0, 1}},    {Side::kRight, {0, 1, 0}, {0, 0, 1}},
      {Side::kSuperior, {0, 0, 1}, {1, 0, 0}}, {Side::kInferior, {0, 0, -1}, {1, 0, 0}},
  };
  for (const auto& e : expected) {
    const Scene s = scene_of(path("permuted.nii"), e.side);
    const Vec3 toward = normalized(s.view.eye - s.view.look_at);
    EXPECT_NEAR(dot(toward, e.toward_eye), 1, 1e-9) << side_name(e.side);
    EXPECT_NEAR(dot(normalized(s.view.up), e.up), 1, 1e-9) << side_name(e.side);
    // One volume size beyond the face it looks at.
    const Volume& v = s.volume;
    double face = 0;
    for (int a = 0; a < 3; ++a) {
      face += 0.5 * (v.dims[a] - 1) * v.spacing[a] * std::fabs(e.toward_eye[a]);
    }
    EXPECT_NEAR(norm(s.view.eye - s.view.look_at), face + kLargestExtent, 1e-9)
        << side_name(e.side);
  }
}

TEST_F(Anatomy, AFileWithoutOrientationIsViewedFromMinusZAndSaysSo) {
  Volume bare = as_ras();
  bare.orientation.reset();
  save_nifti(bare, path("bare.nii"), VoxelType::kUint8);
  save_raw(bare, path("bare.raw"), VoxelType::kUint8, Endian::kLittle);
  SceneRequest raw;
  raw.volume_path = path("bare.raw");
  raw.raw.dims = {kDims[0], kDims[1], kDims[2]};
  raw.raw.spacing = kSpacing;
  for (const Scene& s : {scene_of(path("bare.nii")), load_scene(raw)}) {
    EXPECT_NE(s.view_note.find("records no orientation"), std::string::npos) << s.source;
    const Vec3 centre{14.5 * kSpacing[0], 12.5 * kSpacing[1], 10.5 * kSpacing[2]};
    EXPECT_EQ(s.view.eye.x, centre.x);
    EXPECT_EQ(s.view.eye.y, centre.y);
    EXPECT_DOUBLE_EQ(s.view.eye.z, -kLargestExtent);
    EXPECT_EQ(s.view.up.y, -1);
    EXPECT_EQ(s.view.fov_deg, 60);
    EXPECT_FALSE(s.view.mirrored);
  }
}

TEST_F(Anatomy, APhantomsAnteriorIsThePaperView) {
  SceneRequest request;
  request.phantom = "checker:64";
  const Scene paper = load_scene(request);
  const PaperView expected = paper_view(64);
  EXPECT_EQ(paper.view.eye.x, expected.eye.x);
  EXPECT_EQ(paper.view.eye.y, expected.eye.y);
  EXPECT_EQ(paper.view.eye.z, expected.eye.z);
  EXPECT_EQ(paper.view.up.y, -1);
  request.side = Side::kAnterior;
  EXPECT_EQ(load_scene(request).view.eye.z, expected.eye.z);
  request.side = Side::kLeft;  // the +x face
  const Scene left = load_scene(request);
  EXPECT_EQ(left.view.eye.x, 32 + 48);
  EXPECT_EQ(left.view.eye.z, 32);
  EXPECT_TRUE(left.view_note.empty());
  request.side = Side::kSuperior;  // the -y face, the -z face up
  const Scene top = load_scene(request);
  EXPECT_EQ(top.view.eye.y, 32 - 48);
  EXPECT_EQ(top.view.up.z, -1);
}

TEST_F(Anatomy, ViewConflictsWithAnExplicitEye) {
  SceneRequest request;
  request.phantom = "checker:32";
  request.side = Side::kRight;
  request.eye = Vec3{16, 16, -20};
  EXPECT_THROW(load_scene(request), InputError);
  EXPECT_THROW(parse_side("front"), InputError);
}

}  // namespace
}  // namespace erp
