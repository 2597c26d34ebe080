// libFuzzer harness: the NRRD reader. An input is an attached .nrrd file, or, when it holds the
// separator "\n#DATA\n", a detached .nhdr header (before it) and its data file in.raw (after).
#include <cstring>
#include <string>

#include "fuzz_support.h"
#include "reference/error.h"
#include "reference/volume_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char kSeparator[] = "\n#DATA\n";
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t split = bytes.find(kSeparator);
  std::string path;
  if (split == std::string::npos) {
    path = erp::fuzz::write_file("in.nrrd", data, size);
  } else {
    const std::size_t rest = split + std::strlen(kSeparator);
    path = erp::fuzz::write_file("in.nhdr", data, split + 1);
    erp::fuzz::write_file("in.raw", data + rest, size - rest);
  }
  try {
    erp::load_volume(path, {}, erp::fuzz::kMaxFuzzVoxels);
  } catch (const erp::InputError&) {
  }
  return 0;
}
