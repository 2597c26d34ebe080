#pragma once
// The data section of an NRRD file, read by erp rather than by teem: teem 1.11 leaks its inflate
// state on a corrupt or short gzip section, and allocates the whole volume before it finds the
// data short. Here memory grows only as data arrives, and every failure is an InputError.

#include <cstdint>
#include <string>
#include <vector>

namespace erp {

// Where the data lies and how it is stored, from the header.
struct NrrdDataSource {
  std::string path;          // the data file: the header's own file when the data is attached
  std::uint64_t offset = 0;  // where the data file's content starts (after an attached header)
  unsigned line_skip = 0;    // "line skip": lines to pass over first
  long byte_skip = 0;        // "byte skip": then bytes (of the decoded data for gzip); -1 for
                             // raw means the data ends the file
  bool gzip = false;
};

// Exactly `bytes` bytes of decoded data; throws InputError naming `what` when the data is
// missing, short or corrupt.
std::vector<unsigned char> read_nrrd_data(const NrrdDataSource& source, std::size_t bytes,
                                          const std::string& what);

}  // namespace erp
