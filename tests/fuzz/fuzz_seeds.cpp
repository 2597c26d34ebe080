// Writes each harness's seed corpus into DIR/<harness>/ with the writers the tests use (a small
// checker phantom as NRRD, gzip NRRD, detached NRRD, NIfTI, gzip NIfTI and raw of every type)
// and the repository's transfer-function and constraints files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "reference/phantom.h"
#include "reference/volume_io.h"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR SOURCE_DIR\n");
    return 2;
  }
  const fs::path out = argv[1], source = argv[2], tmp = out / "tmp";
  for (const char* h : {"nrrd", "nifti", "raw", "transfer_function", "constraints", "tmp"}) {
    fs::create_directories(out / h);
  }
  const erp::Volume v = erp::make_phantom("checker:8:2");
  erp::save_nrrd(v, (out / "nrrd" / "uchar.nrrd").string(), erp::VoxelType::kUint8, false);
  erp::save_nrrd(v, (out / "nrrd" / "ushort_gzip.nrrd").string(), erp::VoxelType::kUint16, true);
  erp::save_nrrd(v, (tmp / "short.nrrd").string(), erp::VoxelType::kInt16, false);
  // A detached header naming its data file, with the data after the harness's separator.
  const std::string raw8 = [&] {
    erp::save_raw(v, (tmp / "v.raw").string(), erp::VoxelType::kUint8, erp::Endian::kLittle);
    return read(tmp / "v.raw");
  }();
  write(out / "nrrd" / "detached.nhdr",
        "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nspacings: 1 1 2.5\nencoding: raw\n"
        "data file: in.raw\n\n#DATA\n" +
            raw8);
  write(out / "nrrd" / "short.nrrd", read(tmp / "short.nrrd"));
  erp::save_nifti(v, (out / "nifti" / "uchar.nii").string(), erp::VoxelType::kUint8);
  erp::save_nifti(v, (out / "nifti" / "short.nii.gz").string(), erp::VoxelType::kInt16);
  const erp::VoxelType types[3] = {erp::VoxelType::kUint8, erp::VoxelType::kUint16,
                                   erp::VoxelType::kInt16};
  for (int t = 0; t < 3; ++t) {
    for (int endian = 0; endian < 2; ++endian) {
      erp::save_raw(v, (tmp / "v.raw").string(), types[t],
                    endian ? erp::Endian::kBig : erp::Endian::kLittle);
      const char options[11] = {8,  0,  8, 0, 8, 0, static_cast<char>(t), static_cast<char>(endian),
                                10, 10, 25};
      write(out / "raw" / ("t" + std::to_string(t) + "e" + std::to_string(endian)),
            std::string(options, sizeof options) + read(tmp / "v.raw"));
    }
  }
  write(out / "transfer_function" / "two.json",
        "{\"points\": [{\"value\": 0, \"rgba\": [0,0,0,0]}, {\"value\": 1, \"rgba\": "
        "[1,0.5,0.2,0.5]}]}");
  write(out / "transfer_function" / "three.json",
        "{\"points\": [{\"value\": 0.1, \"rgba\": [0,0,1,0]}, {\"value\": 0.5, \"rgba\": "
        "[1,1,1,1]}, {\"value\": 0.9, \"rgba\": [1,0,0,0.2]}]}");
  for (const char* name : {"formats.json", "pipeline.json"}) {
    fs::copy_file(source / "constraints" / name, out / "constraints" / name,
                  fs::copy_options::overwrite_existing);
  }
  fs::remove_all(tmp);
  return 0;
}
