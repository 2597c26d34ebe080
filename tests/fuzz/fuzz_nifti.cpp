// libFuzzer harness: the NIfTI-1 reader, as .nii.gz when the input starts with the gzip magic
// number and as .nii otherwise.
#include "fuzz_support.h"
#include "reference/error.h"
#include "reference/volume_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const std::string path = erp::fuzz::write_file(gzip ? "in.nii.gz" : "in.nii", data, size);
  try {
    erp::load_volume(path, {}, erp::fuzz::kMaxFuzzVoxels);
  } catch (const erp::InputError&) {
  }
  return 0;
}
