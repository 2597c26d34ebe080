#include "reference/volume_io.h"

#include <fcntl.h>
#include <libdeflate.h>
#include <nifti1_io.h>
#include <teem/nrrd.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>

#include "reference/error.h"
#include "reference/nrrd_data.h"

namespace erp {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

std::array<double, 2> type_range(VoxelType type) {
  switch (type) {
    case VoxelType::kUint8:
      return {0, 255};
    case VoxelType::kUint16:
      return {0, 65535};
    case VoxelType::kInt16:
      return {-32768, 32767};
  }
  return {0, 1};
}

// Takes `count` stored values of `type` into the volume's codes (allocated here), swapping bytes
// when the file's byte order differs from this machine's (little-endian x86/ARM is all erp
// targets).
void decode(const unsigned char* bytes, std::size_t count, VoxelType type, Endian endian,
            Volume& v) {
  v.allocate(type);
  if (type == VoxelType::kUint8 || endian == Endian::kLittle) {
    std::copy_n(bytes, count * voxel_bytes(type), v.bytes.data());
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    v.bytes[2 * i] = bytes[2 * i + 1];
    v.bytes[2 * i + 1] = bytes[2 * i];
  }
}

long long quantize(float v, VoxelType type) {
  const auto range = type_range(type);
  return static_cast<long long>(
      std::clamp(std::nearbyint(static_cast<double>(v)), range[0], range[1]));
}

std::vector<unsigned char> encode(const Volume& volume, VoxelType type, Endian endian) {
  std::vector<unsigned char> bytes(volume.voxel_count() * voxel_bytes(type));
  for (std::size_t i = 0; i < volume.voxel_count(); ++i) {
    const long long q = quantize(volume.value(i), type);
    if (type == VoxelType::kUint8) {
      bytes[i] = static_cast<unsigned char>(q);
      continue;
    }
    const auto u = static_cast<std::uint16_t>(q & 0xffff);
    const unsigned char lo = u & 0xff, hi = u >> 8;
    bytes[2 * i] = endian == Endian::kLittle ? lo : hi;
    bytes[2 * i + 1] = endian == Endian::kLittle ? hi : lo;
  }
  return bytes;
}

void check_spacing(const std::array<double, 3>& spacing, const std::string& what) {
  for (double s : spacing) {
    if (!(s > 0) || !std::isfinite(s) || s > 1e6) {
      throw InputError(what + ": voxel spacing " + std::to_string(s) + " is not a positive size");
    }
  }
}

// A direction matrix that can place a view: finite, and not flat along any axis.
std::optional<Orientation> usable(const std::array<Vec3, 3>& ras, const std::string& source) {
  for (const Vec3& column : ras) {
    if (!std::isfinite(norm(column))) return std::nullopt;
  }
  const double det = dot(ras[0], cross(ras[1], ras[2]));
  const double scale = norm(ras[0]) * norm(ras[1]) * norm(ras[2]);
  if (!(std::fabs(det) > 1e-6 * scale)) return std::nullopt;
  return Orientation{ras, source};
}

// ---------------------------------------------------------------- raw
Volume load_raw(const std::string& path, const RawLayout& raw, std::size_t max_voxels) {
  const auto& dims = *raw.dims;
  check_dims(dims, "--dims", max_voxels);
  check_spacing(raw.spacing, "--spacing");
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw InputError("cannot open raw volume '" + path + "'");
  const auto size = static_cast<long long>(file.tellg());
  const long long expected =
      dims[0] * dims[1] * dims[2] * static_cast<long long>(voxel_bytes(raw.type));
  if (size != expected) {
    throw InputError("raw volume '" + path + "' has " + std::to_string(size) +
                     " bytes but --dims " + std::to_string(dims[0]) + "," +
                     std::to_string(dims[1]) + "," + std::to_string(dims[2]) + " of " +
                     voxel_type_name(raw.type) + " needs " + std::to_string(expected) +
                     (size < expected ? " (truncated)" : ""));
  }
  LargeVector<unsigned char> bytes(static_cast<std::size_t>(size));
  file.seekg(0);
  file.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!file) throw InputError("cannot read raw volume '" + path + "'");
  Volume v;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  v.spacing = raw.spacing;
  v.natural_range = type_range(raw.type);
  if (raw.type == VoxelType::kUint8 || raw.endian == Endian::kLittle) {
    v.type = raw.type;
    v.bytes = std::move(bytes);  // already the codes, in this machine's order
  } else {
    decode(bytes.data(), v.voxel_count(), raw.type, raw.endian, v);
  }
  return v;
}

// ---------------------------------------------------------------- NRRD (teem)
std::string teem_error() {
  char* text = biffGetDone(NRRD);
  std::string all = text ? text : "";
  std::free(text);
  // biff stacks messages caller-first; the deepest (last) line names the actual cause.
  std::string last;
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string::npos) end = all.size();
    std::string line = all.substr(start, end - start);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
    start = end + 1;
  }
  const auto colon = last.find(": ");
  if (last.rfind("[nrrd]", 0) == 0 && colon != std::string::npos) last = last.substr(colon + 2);
  return last.empty() ? "unreadable" : last;
}

struct NrrdDeleter {
  void operator()(Nrrd* n) const { nrrdNuke(n); }
};

struct NrrdIoDeleter {
  void operator()(NrrdIoState* n) const { nrrdIoStateNix(n); }
};

// A header line's field name and value ("name: value"), or an empty name.
std::pair<std::string, std::string> nrrd_field(const std::string& line) {
  const auto colon = line.find(": ");
  if (colon == std::string::npos || line.compare(0, 1, "#") == 0) return {};
  std::string value = line.substr(colon + 2);
  while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) value.pop_back();
  return {line.substr(0, colon), value};
}

// teem parses the header (from its text, without data); erp reads the data (nrrd_data.h).
// Encodings raw and gzip, data attached or in one detached file.
// The NRRD "space directions" in RAS, for the anatomical spaces (RAS, LAS, LPS and their
// time-series forms); a scanner or generic space says nothing about the patient.
std::optional<Orientation> nrrd_orientation(const Nrrd* n) {
  Vec3 sign;
  switch (n->space) {
    case nrrdSpaceRightAnteriorSuperior:
    case nrrdSpaceRightAnteriorSuperiorTime:
      sign = {1, 1, 1};
      break;
    case nrrdSpaceLeftAnteriorSuperior:
    case nrrdSpaceLeftAnteriorSuperiorTime:
      sign = {-1, 1, 1};
      break;
    case nrrdSpaceLeftPosteriorSuperior:
    case nrrdSpaceLeftPosteriorSuperiorTime:
      sign = {-1, -1, 1};
      break;
    default:
      return std::nullopt;
  }
  if (n->spaceDim < 3) return std::nullopt;
  std::array<Vec3, 3> ras;
  for (unsigned a = 0; a < 3; ++a) {
    const double* d = n->axis[a].spaceDirection;
    ras[a] = {sign.x * d[0], sign.y * d[1], sign.z * d[2]};
  }
  return usable(ras, "space directions");
}

Volume load_nrrd(const std::string& path, std::size_t max_voxels) {
  const std::string what = "NRRD '" + path + "'";
  // The header's text: read in steps until its empty line (or a MiB of text) has arrived.
  std::string text;
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError("cannot read " + what + ": missing or unreadable file");
    constexpr std::size_t kStep = 16 << 10, kMaxHeader = 1 << 20;
    while (file && text.size() < kMaxHeader && text.find("\n\n") == std::string::npos &&
           text.find("\n\r\n") == std::string::npos) {
      const std::size_t at = text.size();
      text.resize(at + kStep);
      file.read(text.data() + at, kStep);
      text.resize(at + static_cast<std::size_t>(file.gcount()));
    }
  }
  // Header lines up to the first empty one; the data file's line is erp's to follow.
  std::string header, data_file;
  std::size_t at = 0;
  bool ended = false;
  while (at < text.size()) {
    std::size_t eol = text.find('\n', at);
    if (eol == std::string::npos) eol = text.size();
    std::string line = text.substr(at, eol - at);
    at = std::min(text.size(), eol + 1);
    if (line.empty() || line == "\r") {
      ended = true;
      break;
    }
    if (line.find('\0') != std::string::npos) break;
    const auto [name, value] = nrrd_field(line);
    if (name == "data file" || name == "datafile") {
      data_file = value;
      continue;
    }
    header += line + "\n";
  }
  if (!ended && data_file.empty()) {
    throw InputError("cannot read " + what + ": no end of header (an empty line) in its first MiB");
  }
  if (header.rfind("NRRD", 0) != 0) throw InputError("cannot read " + what + ": not a NRRD file");
  std::unique_ptr<Nrrd, NrrdDeleter> nrrd(nrrdNew());
  std::unique_ptr<NrrdIoState, NrrdIoDeleter> nio(nrrdIoStateNew());
  nio->skipData = 1;
  header += "\n";
  if (nrrdStringRead(nrrd.get(), header.c_str(), nio.get())) {
    throw InputError("cannot read " + what + ": " + teem_error());
  }
  const Nrrd* n = nrrd.get();
  if (n->dim != 3) {
    throw InputError(what + " has " + std::to_string(n->dim) + " axes; a scalar volume needs 3");
  }
  std::array<long long, 3> dims{};
  for (unsigned a = 0; a < 3; ++a) dims[a] = static_cast<long long>(n->axis[a].size);
  check_dims(dims, what, max_voxels);
  VoxelType type;
  switch (n->type) {
    case nrrdTypeUChar:
      type = VoxelType::kUint8;
      break;
    case nrrdTypeUShort:
      type = VoxelType::kUint16;
      break;
    case nrrdTypeShort:
      type = VoxelType::kInt16;
      break;
    default:
      throw InputError(what + " has voxel type '" + std::string(airEnumStr(nrrdType, n->type)) +
                       "'; erp reads uint8, uint16 and int16");
  }
  if (nio->encoding != nrrdEncodingRaw && nio->encoding != nrrdEncodingGzip) {
    throw InputError(what + " has encoding '" + std::string(nio->encoding->name) +
                     "'; erp reads raw and gzip");
  }
  if (voxel_bytes(type) > 1 && nio->endian != airEndianLittle && nio->endian != airEndianBig) {
    throw InputError(what + " has 16-bit voxels but no \"endian\" field");
  }
  std::array<double, 3> spacing{1, 1, 1};
  for (unsigned a = 0; a < 3; ++a) {
    double s = 1;
    double direction[NRRD_SPACE_DIM_MAX];
    const int status = nrrdSpacingCalculate(n, a, &s, direction);
    if (status == nrrdSpacingStatusDirection) {
      spacing[a] = s;  // length of the space direction vector
    } else if (status == nrrdSpacingStatusScalarNoSpace ||
               status == nrrdSpacingStatusScalarWithSpace) {
      spacing[a] = std::fabs(s);
    }
  }
  check_spacing(spacing, what);
  const std::optional<Orientation> orientation = nrrd_orientation(n);

  NrrdDataSource source;
  source.gzip = nio->encoding == nrrdEncodingGzip;
  source.line_skip = nio->lineSkip;
  source.byte_skip = nio->byteSkip;
  if (data_file.empty()) {
    source.path = path;
    source.offset = at;
  } else {
    if (data_file == "LIST" || data_file.find(' ') != std::string::npos) {
      throw InputError(what + " names several data files; erp reads one");
    }
    const auto slash = path.find_last_of('/');
    source.path = data_file[0] == '/' || slash == std::string::npos
                      ? data_file
                      : path.substr(0, slash + 1) + data_file;
  }
  Volume v;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  v.spacing = spacing;
  v.orientation = orientation;
  v.natural_range = type_range(type);
  const auto bytes = read_nrrd_data(source, v.voxel_count() * voxel_bytes(type), what);
  decode(bytes.data(), v.voxel_count(), type,
         nio->endian == airEndianBig ? Endian::kBig : Endian::kLittle, v);
  return v;
}

// ---------------------------------------------------------------- NIfTI-1 (nifticlib)
constexpr int kNiftiMsbFirst = 2;  // nifti1_io.h's MSB_FIRST, which the header #undefs

struct NiftiDeleter {
  void operator()(nifti_image* n) const { nifti_image_free(n); }
};

// nifticlib prints some complaints to stderr whatever its debug level; the user gets our one
// line instead, so stderr is pointed at /dev/null while it parses a header.
class QuietStderr {
 public:
  QuietStderr() : saved_(dup(STDERR_FILENO)) {
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
      std::fflush(stderr);
      dup2(null_fd, STDERR_FILENO);
      close(null_fd);
    }
  }
  ~QuietStderr() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      dup2(saved_, STDERR_FILENO);
      close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

nifti_image* read_nifti_header(const std::string& path) {
  QuietStderr quiet;
  nifti_set_debug_level(0);
  return nifti_image_read(path.c_str(), 0);
}

// A gzip file read whole and inflated in one call, `out` left holding the `needed` bytes from
// `offset` on:
// several times faster than streaming through zlib. Only when the gzip trailer says the file
// inflates to exactly offset + needed bytes; anything else (a short or padded file, several
// members) is left to read_streamed, which counts what is there.
bool inflate_whole(const char* gz_path, std::int64_t offset, std::size_t needed,
                   LargeVector<unsigned char>& out) {
  std::ifstream file(gz_path, std::ios::binary | std::ios::ate);
  if (!file) return false;
  const std::streamoff size = file.tellg();
  if (size < 18) return false;
  LargeVector<unsigned char> packed(static_cast<std::size_t>(size));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(packed.data()), size)) return false;
  const unsigned char* tail = packed.data() + packed.size() - 4;
  const std::uint32_t isize = tail[0] | tail[1] << 8 | tail[2] << 16 | std::uint32_t{tail[3]} << 24;
  const std::size_t total = static_cast<std::size_t>(offset) + needed;
  if (isize != static_cast<std::uint32_t>(total)) return false;
  out.resize(total);
  std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> inflater(
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor);
  std::size_t in_used = 0, out_made = 0;
  if (!inflater ||
      libdeflate_gzip_decompress_ex(inflater.get(), packed.data(), packed.size(), out.data(),
                                    out.size(), &in_used, &out_made) != LIBDEFLATE_SUCCESS ||
      out_made != total || in_used != packed.size()) {
    out.clear();
    return false;
  }
  std::memmove(out.data(), out.data() + offset, needed);
  out.resize(needed);
  return true;
}

// The data read through nifticlib's zlib stream in steps, so a header claiming a huge volume
// over a short file allocates no more than the file holds.
void read_streamed(const char* data_path, std::int64_t offset, std::size_t needed,
                   const std::string& path, LargeVector<unsigned char>& bytes) {
  bytes.clear();
  znzFile file = znzopen(data_path, "rb", nifti_is_gzfile(data_path));
  if (znz_isnull(file)) throw InputError("NIfTI '" + path + "': cannot open its voxel data");
  if (offset >= 0 && znzseek(file, static_cast<long>(offset), SEEK_SET) >= 0) {
    constexpr std::size_t kStep = std::size_t{64} << 20;
    while (bytes.size() < needed) {
      const std::size_t at = bytes.size();
      bytes.resize(std::min(needed, at + kStep));
      const std::size_t got = znzread(bytes.data() + at, 1, bytes.size() - at, file);
      bytes.resize(at + got);
      if (got == 0) break;
    }
  }
  znzclose(file);
}

// The sform where the file sets one, else the qform (nifticlib builds a qform matrix from the
// pixel sizes even where qform_code is 0, so the codes decide). NIfTI's world is RAS.
std::optional<Orientation> nifti_orientation(const nifti_image& nim) {
  const auto columns = [](const mat44& m) {
    std::array<Vec3, 3> ras;
    for (int a = 0; a < 3; ++a) ras[a] = {m.m[0][a], m.m[1][a], m.m[2][a]};
    return ras;
  };
  if (nim.sform_code > 0) return usable(columns(nim.sto_xyz), "sform");
  if (nim.qform_code > 0) return usable(columns(nim.qto_xyz), "qform");
  return std::nullopt;
}

Volume load_nifti(const std::string& path, std::size_t max_voxels) {
  std::unique_ptr<nifti_image, NiftiDeleter> nim(read_nifti_header(path));
  if (!nim) throw InputError("cannot read NIfTI '" + path + "': missing file or corrupt header");
  const int ndim = nim->dim[0];
  if (ndim < 3 || ndim > 7) {
    throw InputError("NIfTI '" + path + "' has " + std::to_string(ndim) +
                     " dimensions; a scalar volume needs 3");
  }
  for (int d = 4; d <= ndim; ++d) {
    if (nim->dim[d] != 1) {
      throw InputError("NIfTI '" + path + "' has " + std::to_string(nim->dim[d]) +
                       " entries along dimension " + std::to_string(d) +
                       "; erp renders one 3D volume");
    }
  }
  const std::array<long long, 3> dims{nim->nx, nim->ny, nim->nz};
  check_dims(dims, "NIfTI '" + path + "'", max_voxels);
  const std::array<double, 3> spacing{std::fabs(nim->dx), std::fabs(nim->dy), std::fabs(nim->dz)};
  check_spacing(spacing, "NIfTI '" + path + "'");
  VoxelType type;
  switch (nim->datatype) {
    case DT_UINT8:
      type = VoxelType::kUint8;
      break;
    case DT_UINT16:
      type = VoxelType::kUint16;
      break;
    case DT_INT16:
      type = VoxelType::kInt16;
      break;
    default:
      throw InputError("NIfTI '" + path + "' has datatype " +
                       std::string(nifti_datatype_string(nim->datatype)) +
                       "; erp reads uint8, uint16 and int16");
  }
  Volume v;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  v.spacing = spacing;
  v.orientation = nifti_orientation(*nim);
  // nifticlib accepts a short data section silently, so the data is read and counted here.
  const std::size_t needed = v.voxel_count() * voxel_bytes(type);
  LargeVector<unsigned char> bytes;
  if (!(nim->iname_offset >= 0 && nifti_is_gzfile(nim->iname) &&
        inflate_whole(nim->iname, nim->iname_offset, needed, bytes))) {
    read_streamed(nim->iname, nim->iname_offset, needed, path, bytes);
  }
  if (bytes.size() != needed) {
    throw InputError("NIfTI '" + path + "': voxel data is truncated (" +
                     std::to_string(bytes.size()) + " of " + std::to_string(needed) + " bytes)");
  }
  const Endian endian = nim->byteorder == kNiftiMsbFirst ? Endian::kBig : Endian::kLittle;
  if (type == VoxelType::kUint8 || endian == Endian::kLittle) {
    v.type = type;
    v.bytes = std::move(bytes);  // already the codes, in this machine's order
  } else {
    decode(bytes.data(), v.voxel_count(), type, endian, v);
  }
  auto range = type_range(type);
  const bool scaled = nim->scl_slope != 0 && std::isfinite(nim->scl_slope) &&
                      !(nim->scl_slope == 1 && nim->scl_inter == 0);
  if (scaled) {
    const float slope = nim->scl_slope, inter = nim->scl_inter;
    v.slope = slope, v.intercept = inter;
    range = {range[0] * slope + inter, range[1] * slope + inter};
    if (range[0] > range[1]) std::swap(range[0], range[1]);
  }
  if (nim->cal_max > nim->cal_min) range = {nim->cal_min, nim->cal_max};
  v.natural_range = range;
  return v;
}

}  // namespace

Volume load_volume(const std::string& path, const RawLayout& raw, std::size_t max_voxels) {
  if (raw.dims) return load_raw(path, raw, max_voxels);
  if (ends_with(path, ".nrrd") || ends_with(path, ".nhdr")) return load_nrrd(path, max_voxels);
  if (ends_with(path, ".nii") || ends_with(path, ".nii.gz")) return load_nifti(path, max_voxels);
  throw InputError("cannot tell the format of '" + path +
                   "': use .nrrd, .nhdr, .nii or .nii.gz, or give --dims and --type for raw");
}

void save_raw(const Volume& volume, const std::string& path, VoxelType type, Endian endian) {
  const auto bytes = encode(volume, type, endian);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));
  if (!file) throw InputError("cannot write '" + path + "'");
}

void save_nrrd(const Volume& volume, const std::string& path, VoxelType type, bool gzip) {
  auto bytes = encode(volume, type, Endian::kLittle);
  const int nrrd_type = type == VoxelType::kUint8    ? nrrdTypeUChar
                        : type == VoxelType::kUint16 ? nrrdTypeUShort
                                                     : nrrdTypeShort;
  std::unique_ptr<Nrrd, NrrdDeleter> holder(nrrdNew());
  Nrrd* n = holder.get();
  if (nrrdWrap_va(n, bytes.data(), nrrd_type, 3, static_cast<size_t>(volume.dims[0]),
                  static_cast<size_t>(volume.dims[1]), static_cast<size_t>(volume.dims[2]))) {
    throw InputError("cannot wrap NRRD for '" + path + "': " + teem_error());
  }
  if (volume.orientation) {
    // NRRD gives a space-direction vector or a spacing per axis, not both.
    n->space = nrrdSpaceRightAnteriorSuperior;
    n->spaceDim = 3;
    for (int a = 0; a < 3; ++a) {
      const Vec3 d = volume.orientation->ras_per_index[a];
      n->axis[a].spaceDirection[0] = d.x;
      n->axis[a].spaceDirection[1] = d.y;
      n->axis[a].spaceDirection[2] = d.z;
    }
    for (int a = 0; a < 3; ++a) n->spaceOrigin[a] = 0;
  } else {
    for (int a = 0; a < 3; ++a) n->axis[a].spacing = volume.spacing[a];
  }
  NrrdIoState* nio = nrrdIoStateNew();
  nio->encoding = gzip ? nrrdEncodingGzip : nrrdEncodingRaw;
  const int failed = nrrdSave(path.c_str(), n, nio);
  nrrdIoStateNix(nio);
  n->data = nullptr;  // owned by `bytes`
  if (failed) throw InputError("cannot write NRRD '" + path + "': " + teem_error());
}

void save_nifti(const Volume& volume, const std::string& path, VoxelType type) {
  nifti_set_debug_level(0);
  const int datatype = type == VoxelType::kUint8    ? DT_UINT8
                       : type == VoxelType::kUint16 ? DT_UINT16
                                                    : DT_INT16;
  const int dims[8] = {3, volume.dims[0], volume.dims[1], volume.dims[2], 1, 1, 1, 1};
  std::unique_ptr<nifti_image, NiftiDeleter> nim(nifti_make_new_nim(dims, datatype, 0));
  if (!nim) throw InputError("cannot create NIfTI header for '" + path + "'");
  nim->dx = nim->pixdim[1] = static_cast<float>(volume.spacing[0]);
  nim->dy = nim->pixdim[2] = static_cast<float>(volume.spacing[1]);
  nim->dz = nim->pixdim[3] = static_cast<float>(volume.spacing[2]);
  if (volume.orientation) {
    nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    nim->qform_code = NIFTI_XFORM_UNKNOWN;
    for (int a = 0; a < 3; ++a) {
      const Vec3 d = volume.orientation->ras_per_index[a];
      nim->sto_xyz.m[0][a] = static_cast<float>(d.x);
      nim->sto_xyz.m[1][a] = static_cast<float>(d.y);
      nim->sto_xyz.m[2][a] = static_cast<float>(d.z);
      nim->sto_xyz.m[3][a] = 0;
    }
    for (int r = 0; r < 3; ++r) nim->sto_xyz.m[r][3] = 0;
    nim->sto_xyz.m[3][3] = 1;
  }
  auto bytes = encode(volume, type, Endian::kLittle);
  nim->data = bytes.data();
  if (nifti_set_filenames(nim.get(), path.c_str(), 0, 1) != 0) {
    nim->data = nullptr;
    throw InputError("cannot name NIfTI output '" + path + "'");
  }
  nifti_image_write(nim.get());
  nim->data = nullptr;  // owned by `bytes`
  std::ifstream check(path, std::ios::binary);
  if (!check) throw InputError("cannot write NIfTI '" + path + "'");
}

}  // namespace erp
