#include "reference/nrrd_data.h"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <limits>

#include "reference/error.h"

namespace erp {
namespace {

// Output grows in steps of this, so a header claiming a huge volume over a short file costs
// no more memory than the file holds.
constexpr std::size_t kGrowth = std::size_t{64} << 20;

void skip_lines(std::istream& in, unsigned lines, const std::string& what) {
  for (unsigned i = 0; i < lines; ++i) {
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    if (!in)
      throw InputError(what + ": the data ends within its " + std::to_string(lines) +
                       " skipped lines");
  }
}

std::vector<unsigned char> read_raw(std::ifstream& in, std::size_t bytes, long byte_skip,
                                    const std::string& what) {
  if (byte_skip == -1) {
    // The data is the last `bytes` bytes of the file.
    const std::streamoff here = in.tellg();
    in.seekg(0, std::ios::end);
    const std::streamoff end = in.tellg();
    if (end - here < static_cast<std::streamoff>(bytes)) {
      throw InputError(what + ": voxel data is truncated (" + std::to_string(end - here) + " of " +
                       std::to_string(bytes) + " bytes)");
    }
    in.seekg(end - static_cast<std::streamoff>(bytes));
  } else {
    in.seekg(byte_skip, std::ios::cur);
  }
  std::vector<unsigned char> out;
  while (in && out.size() < bytes) {
    const std::size_t at = out.size();
    out.resize(std::min(bytes, at + kGrowth));
    in.read(reinterpret_cast<char*>(out.data() + at),
            static_cast<std::streamsize>(out.size() - at));
    out.resize(at + static_cast<std::size_t>(in.gcount()));
  }
  if (out.size() < bytes) {
    throw InputError(what + ": voxel data is truncated (" + std::to_string(out.size()) + " of " +
                     std::to_string(bytes) + " bytes)");
  }
  return out;
}

std::vector<unsigned char> read_gzip(std::ifstream& in, std::size_t bytes, long byte_skip,
                                     const std::string& what) {
  if (byte_skip < 0) throw InputError(what + ": byte skip -1 applies to raw data only");
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw InputError(what + ": cannot start zlib");
  std::vector<unsigned char> out;
  std::vector<unsigned char> chunk(1 << 16);
  const std::size_t want = bytes + static_cast<std::size_t>(byte_skip);
  int status = Z_OK;
  while (out.size() < want && status != Z_STREAM_END) {
    if (z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(chunk.size()));
      z.next_in = chunk.data();
      z.avail_in = static_cast<uInt>(in.gcount());
      if (z.avail_in == 0) break;  // the file ended inside the stream
    }
    const std::size_t at = out.size();
    out.resize(std::min(want, at + kGrowth));
    z.next_out = out.data() + at;
    z.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - at, 1u << 30));
    status = inflate(&z, Z_NO_FLUSH);
    out.resize(at + (static_cast<std::size_t>(z.next_out - (out.data() + at))));
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
      inflateEnd(&z);
      throw InputError(what + ": corrupt gzip data (" + std::string(z.msg ? z.msg : "zlib") + ")");
    }
  }
  inflateEnd(&z);
  if (out.size() < want) {
    throw InputError(what + ": voxel data is truncated (" +
                     std::to_string(out.size() > static_cast<std::size_t>(byte_skip)
                                        ? out.size() - static_cast<std::size_t>(byte_skip)
                                        : 0) +
                     " of " + std::to_string(bytes) + " bytes after decompression)");
  }
  out.erase(out.begin(), out.begin() + byte_skip);
  return out;
}

}  // namespace

std::vector<unsigned char> read_nrrd_data(const NrrdDataSource& source, std::size_t bytes,
                                          const std::string& what) {
  std::ifstream in(source.path, std::ios::binary);
  if (!in) throw InputError(what + ": cannot open its data file '" + source.path + "'");
  in.seekg(static_cast<std::streamoff>(source.offset));
  if (!in) throw InputError(what + ": the data section is missing");
  if (source.byte_skip < -1) throw InputError(what + ": byte skip must be -1 or more");
  skip_lines(in, source.line_skip, what);
  return source.gzip ? read_gzip(in, bytes, source.byte_skip, what)
                     : read_raw(in, bytes, source.byte_skip, what);
}

}  // namespace erp
