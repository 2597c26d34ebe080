#pragma once
// Shared by the libFuzzer harnesses: one scratch folder per process for the files a loader
// reads, and the voxel limit the harnesses load with (the loaders' own limit check, at a size
// a fuzzer can afford: a volume the header declares larger is refused before allocation).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace erp::fuzz {

constexpr std::size_t kMaxFuzzVoxels = std::size_t{1} << 22;

inline const std::string& scratch() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/erp_fuzz_XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    return pattern;
  }();
  return dir;
}

// Writes bytes to scratch()/name and returns the path.
inline std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace erp::fuzz
