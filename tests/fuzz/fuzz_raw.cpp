// libFuzzer harness: the raw reader with --dims, --type, --endian and --spacing. The first 11
// bytes of an input are the options (three little-endian 16-bit sizes, the type, the byte
// order, three signed spacings in tenths of a voxel); the rest is the file.
#include <array>

#include "fuzz_support.h"
#include "reference/error.h"
#include "reference/volume_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kOptions = 11;
  if (size < kOptions) return 0;
  erp::RawLayout raw;
  std::array<long long, 3> dims{};
  for (int a = 0; a < 3; ++a) dims[a] = data[2 * a] | (data[2 * a + 1] << 8);
  raw.dims = dims;
  const erp::VoxelType types[3] = {erp::VoxelType::kUint8, erp::VoxelType::kUint16,
                                   erp::VoxelType::kInt16};
  raw.type = types[data[6] % 3];
  raw.endian = data[7] & 1 ? erp::Endian::kBig : erp::Endian::kLittle;
  for (int a = 0; a < 3; ++a) raw.spacing[a] = static_cast<std::int8_t>(data[8 + a]) / 10.0;
  const std::string path = erp::fuzz::write_file("in.raw", data + kOptions, size - kOptions);
  try {
    erp::load_volume(path, raw, erp::fuzz::kMaxFuzzVoxels);
  } catch (const erp::InputError&) {
  }
  return 0;
}
