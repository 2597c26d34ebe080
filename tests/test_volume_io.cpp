// Volume loading: round trips through every format and type, the Debian MRI, and bad files.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "reference/error.h"
#include "reference/volume_io.h"

namespace erp {
namespace {

namespace fs = std::filesystem;

class VolumeIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("erp_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static Volume sample_volume(VoxelType type) {
    Volume v;
    v.dims = {5, 4, 3};
    v.spacing = {0.5, 1.25, 2.0};
    v.allocate(type);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> d(code_min(type), code_max(type));
    for (std::size_t i = 0; i < v.voxel_count(); ++i) v.set_code(i, d(rng));
    v.set_code(0, code_min(type));
    v.set_code(1, code_max(type));
    return v;
  }
  static std::vector<float> values(const Volume& v) {
    std::vector<float> out(v.voxel_count());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = v.value(i);
    return out;
  }
  static void expect_same(const Volume& a, const Volume& b, bool spacing = true) {
    EXPECT_EQ(a.dims, b.dims);
    if (spacing) {
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.spacing[i], b.spacing[i], 1e-6);
    }
    EXPECT_EQ(values(a), values(b));
  }
  void write_bytes(const std::string& p, const std::string& bytes) const {
    std::ofstream(p, std::ios::binary) << bytes;
  }

  fs::path dir_;
};

TEST_F(VolumeIo, RoundTripsEveryFormatAndType) {
  for (VoxelType t : {VoxelType::kUint8, VoxelType::kUint16, VoxelType::kInt16}) {
    const Volume v = sample_volume(t);
    const std::string name = voxel_type_name(t);
    save_nrrd(v, path(name + ".nrrd"), t, false);
    expect_same(v, load_volume(path(name + ".nrrd")));
    save_nrrd(v, path(name + "_gz.nrrd"), t, true);
    expect_same(v, load_volume(path(name + "_gz.nrrd")));
    save_nifti(v, path(name + ".nii"), t);
    expect_same(v, load_volume(path(name + ".nii")));
    save_nifti(v, path(name + ".nii.gz"), t);
    expect_same(v, load_volume(path(name + ".nii.gz")));
    for (Endian e : {Endian::kLittle, Endian::kBig}) {
      save_raw(v, path(name + ".raw"), t, e);
      RawLayout raw;
      raw.dims = {5, 4, 3};
      raw.type = t;
      raw.endian = e;
      raw.spacing = v.spacing;
      expect_same(v, load_volume(path(name + ".raw"), raw));
    }
  }
}

TEST_F(VolumeIo, NaturalRangeIsTheTypeRange) {
  const Volume v = sample_volume(VoxelType::kInt16);
  save_nrrd(v, path("a.nrrd"), VoxelType::kInt16, true);
  const Volume back = load_volume(path("a.nrrd"));
  EXPECT_EQ(back.natural_range[0], -32768);
  EXPECT_EQ(back.natural_range[1], 32767);
}

TEST_F(VolumeIo, DebianColin27MriLoads) {
  const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  ASSERT_TRUE(fs::exists(ch2)) << "install Debian's mricron-data (scripts/setup.sh does)";
  const Volume v = load_volume(ch2);
  EXPECT_EQ(v.dims, (std::array<int, 3>{181, 217, 181}));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(v.spacing[a], 1.0, 1e-6);
  float hi = 0;
  for (float x : values(v)) hi = std::max(hi, x);
  EXPECT_GT(hi, 50);
}

TEST_F(VolumeIo, TruncatedAndOversizedRawAreErrors) {
  write_bytes(path("t.raw"), std::string(59, 'x'));
  RawLayout raw;
  raw.dims = {5, 4, 3};
  EXPECT_THROW(load_volume(path("t.raw"), raw), InputError);
  write_bytes(path("t.raw"), std::string(61, 'x'));
  EXPECT_THROW(load_volume(path("t.raw"), raw), InputError);
  raw.type = VoxelType::kUint16;
  write_bytes(path("t.raw"), std::string(60, 'x'));
  try {
    load_volume(path("t.raw"), raw);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST_F(VolumeIo, AbsurdDimensionsAreErrors) {
  RawLayout raw;
  raw.dims = {100000, 10, 10};
  write_bytes(path("a.raw"), "x");
  EXPECT_THROW(load_volume(path("a.raw"), raw), InputError);
  raw.dims = {4096, 4096, 4096};
  EXPECT_THROW(load_volume(path("a.raw"), raw), InputError);
  raw.dims = {0, 10, 10};
  EXPECT_THROW(load_volume(path("a.raw"), raw), InputError);
  write_bytes(path("big.nrrd"),
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 90000 90000 90000\nencoding: raw\n\nx");
  EXPECT_THROW(load_volume(path("big.nrrd")), InputError);
}

TEST_F(VolumeIo, CorruptHeadersAreErrors) {
  write_bytes(path("bad.nrrd"), "NRRD0004\ntype: banana\ndimension: 3\n\n");
  EXPECT_THROW(load_volume(path("bad.nrrd")), InputError);
  write_bytes(path("short.nrrd"),
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n0123456789");
  EXPECT_THROW(load_volume(path("short.nrrd")), InputError);
  write_bytes(path("bad.nii"), std::string(400, '\0'));
  EXPECT_THROW(load_volume(path("bad.nii")), InputError);
  // A valid header with its data cut short.
  const Volume v = sample_volume(VoxelType::kUint8);
  save_nifti(v, path("cut.nii"), VoxelType::kUint8);
  fs::resize_file(path("cut.nii"), fs::file_size(path("cut.nii")) - 10);
  EXPECT_THROW(load_volume(path("cut.nii")), InputError);
  EXPECT_THROW(load_volume(path("missing.nrrd")), InputError);
  EXPECT_THROW(load_volume(path("volume.xyz")), InputError);
}

// .nii.gz is inflated whole when the gzip trailer promises exactly header + data, and streamed
// otherwise; both must give the same volume, and a short file must be refused either way.
TEST_F(VolumeIo, GzipNiftiWholeOrStreamedGivesTheSameVolume) {
  const Volume v = sample_volume(VoxelType::kInt16);
  save_nifti(v, path("plain.nii"), VoxelType::kInt16);
  std::ifstream in(path("plain.nii"), std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(file.size(), 352u);
  // One gzip member (inflated whole), and the same bytes as two members (streamed: the
  // trailer of the last member counts only its own part).
  auto gzip_members = [&](const std::string& name, std::size_t split) {
    for (int member = 0; member < (split < file.size() ? 2 : 1); ++member) {
      gzFile gz = gzopen(path(name).c_str(), member == 0 ? "wb" : "ab");
      ASSERT_NE(gz, nullptr);
      const std::string part = member == 0 ? file.substr(0, split) : file.substr(split);
      ASSERT_EQ(gzwrite(gz, part.data(), static_cast<unsigned>(part.size())),
                static_cast<int>(part.size()));
      gzclose(gz);
    }
  };
  gzip_members("one.nii.gz", file.size());
  gzip_members("two.nii.gz", file.size() / 2);
  expect_same(v, load_volume(path("one.nii.gz")));
  expect_same(v, load_volume(path("two.nii.gz")));
  // The data cut short inside a valid gzip stream, and the gzip stream itself cut short.
  gzFile gz = gzopen(path("short.nii.gz").c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  gzwrite(gz, file.data(), static_cast<unsigned>(file.size() - 7));
  gzclose(gz);
  EXPECT_THROW(load_volume(path("short.nii.gz")), InputError);
  fs::copy_file(path("one.nii.gz"), path("cut.nii.gz"));
  fs::resize_file(path("cut.nii.gz"), fs::file_size(path("cut.nii.gz")) - 30);
  EXPECT_THROW(load_volume(path("cut.nii.gz")), InputError);
}

}  // namespace
}  // namespace erp
