#include "tlm/register_map.h"

#include <stdexcept>

namespace erp::tlm_model {
namespace {

class Writer {
 public:
  void u32(std::uint32_t v) { words.push_back(v); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) {
    u32(static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) & 0xffffffffu));
    u32(static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) >> 32));
  }
  void axis(const hw::AxisRegisters& a) {
    i64(a.first_position), i64(a.first_spacing), i64(a.position_step), i64(a.spacing_step);
    i32(a.rays), i32(a.voxels);
  }
  std::vector<std::uint32_t> words;
};

class Reader {
 public:
  explicit Reader(const std::vector<std::uint32_t>& w) : words_(w) {}
  std::uint32_t u32() {
    if (at_ >= words_.size()) throw std::runtime_error("frame registers: image too short");
    return words_[at_++];
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::int64_t i64() {
    const std::uint64_t lo = u32(), hi = u32();
    return static_cast<std::int64_t>(lo | (hi << 32));
  }
  hw::AxisRegisters axis() {
    hw::AxisRegisters a;
    a.first_position = i64(), a.first_spacing = i64(), a.position_step = i64();
    a.spacing_step = i64(), a.rays = i32(), a.voxels = i32();
    return a;
  }

 private:
  const std::vector<std::uint32_t>& words_;
  std::size_t at_ = 0;
};

constexpr std::uint32_t kMagic = 0x45525031;  // "ERP1"

}  // namespace

std::vector<std::uint32_t> encode_frame(const hw::FrameRegisters& r) {
  Writer w;
  w.u32(kMagic);
  for (const hw::FormatField& f : hw::kFormatFields) w.i32(r.formats.*(f.member));
  for (int a = 0; a < 3; ++a) w.i32(r.dims[a]);
  for (int a = 0; a < 3; ++a) w.u32(static_cast<std::uint32_t>(r.axis[a]) | (r.flip[a] ? 4u : 0u));
  w.u32(r.front_to_back ? 1 : 0);
  w.u32(r.termination_opacity);
  for (int a = 0; a < 3; ++a) w.i32(r.shader.light[a]);
  for (int a = 0; a < 3; ++a) w.i32(r.shader.anisotropy[a]);
  w.i64(static_cast<std::int64_t>(r.shader.fade_reciprocal));
  w.u32(r.shader.phong ? 1 : 0);
  w.u32(static_cast<std::uint32_t>(r.regions.size()));
  for (const hw::RegionRegisters& g : r.regions) {
    w.i32(g.slice_first), w.i32(g.slice_last);
    w.i32(g.x.first), w.i32(g.x.count), w.i32(g.y.first), w.i32(g.y.count);
    w.i32(g.shift_x), w.i32(g.shift_y);
    w.axis(g.step_x), w.axis(g.step_y);
  }
  return w.words;
}

std::vector<std::uint32_t> encode_section(const SectionImage& section) {
  std::vector<std::uint32_t> words = {static_cast<std::uint32_t>(section.baseplane),
                                      static_cast<std::uint32_t>(section.baseplane >> 32),
                                      static_cast<std::uint32_t>(section.rows_from),
                                      static_cast<std::uint32_t>(section.rows_to),
                                      static_cast<std::uint32_t>(section.rows),
                                      static_cast<std::uint32_t>(section.window_rows)};
  const std::vector<std::uint32_t> frame = encode_frame(section.regs);
  words.insert(words.end(), frame.begin(), frame.end());
  if (words.size() * 4 > kSectionStride) throw std::runtime_error("a strip's image overflows");
  return words;
}

SectionImage decode_section(const std::vector<std::uint32_t>& words) {
  constexpr std::size_t kHeader = 6;
  if (words.size() < kHeader) throw std::runtime_error("strip image: too short");
  SectionImage s;
  s.baseplane = words[0] | static_cast<std::uint64_t>(words[1]) << 32;
  s.rows_from = static_cast<int>(words[2]), s.rows_to = static_cast<int>(words[3]);
  s.rows = static_cast<int>(words[4]), s.window_rows = static_cast<int>(words[5]);
  s.regs = decode_frame(std::vector<std::uint32_t>(words.begin() + kHeader, words.end()));
  return s;
}

hw::FrameRegisters decode_frame(const std::vector<std::uint32_t>& words) {
  Reader in(words);
  if (in.u32() != kMagic) throw std::runtime_error("frame registers: bad magic word");
  hw::FrameRegisters r;
  for (const hw::FormatField& f : hw::kFormatFields) r.formats.*(f.member) = in.i32();
  for (int a = 0; a < 3; ++a) r.dims[a] = in.i32();
  for (int a = 0; a < 3; ++a) {
    const std::uint32_t word = in.u32();
    r.axis[a] = static_cast<std::int32_t>(word & 3u);
    r.flip[a] = (word & 4u) != 0;
    if (r.axis[a] > 2) throw std::runtime_error("frame registers: bad axis");
  }
  r.front_to_back = in.u32() != 0;
  r.termination_opacity = in.u32();
  for (int a = 0; a < 3; ++a) r.shader.light[a] = in.i32();
  for (int a = 0; a < 3; ++a) r.shader.anisotropy[a] = in.i32();
  r.shader.fade_reciprocal = static_cast<std::uint64_t>(in.i64());
  r.shader.phong = in.u32() != 0;
  const std::uint32_t count = in.u32();
  if (count == 0 || count > 64) throw std::runtime_error("frame registers: bad region count");
  r.regions.resize(count);
  for (hw::RegionRegisters& g : r.regions) {
    g.slice_first = in.i32(), g.slice_last = in.i32();
    g.x.first = in.i32(), g.x.count = in.i32(), g.y.first = in.i32(), g.y.count = in.i32();
    g.shift_x = in.i32(), g.shift_y = in.i32();
    g.step_x = in.axis(), g.step_y = in.axis();
  }
  return r;
}

std::vector<std::uint32_t> encode_tables(const hw::ShaderTables& t, const hw::Formats& f) {
  std::vector<std::uint32_t> words;
  for (int i = 0; i < (1 << f.voxel_bits); ++i) {
    words.push_back(t.rgba[i][0] | (std::uint32_t{t.rgba[i][1]} << 16));
    words.push_back(t.rgba[i][2] | (std::uint32_t{t.rgba[i][3]} << 16));
  }
  for (int i = 0; i < (1 << f.normal_bits); ++i) {
    words.push_back(t.reflectance[i][0] | (std::uint32_t{t.reflectance[i][1]} << 16));
  }
  return words;
}

TableEntries decode_tables(const std::vector<std::uint32_t>& words, const hw::Formats& f,
                           hw::ShaderTables& t) {
  const std::size_t need = 2u * (1u << f.voxel_bits) + (1u << f.normal_bits);
  if (words.size() < need) throw std::runtime_error("shader tables: image too short");
  std::size_t at = 0;
  TableEntries loaded;
  for (int i = 0; i < (1 << f.voxel_bits); ++i, at += 2, ++loaded.rgba) {
    t.rgba[i][0] = static_cast<std::uint16_t>(words[at] & 0xffff);
    t.rgba[i][1] = static_cast<std::uint16_t>(words[at] >> 16);
    t.rgba[i][2] = static_cast<std::uint16_t>(words[at + 1] & 0xffff);
    t.rgba[i][3] = static_cast<std::uint16_t>(words[at + 1] >> 16);
  }
  for (int i = 0; i < (1 << f.normal_bits); ++i, ++at, ++loaded.reflectance) {
    t.reflectance[i][0] = static_cast<std::uint16_t>(words[at] & 0xffff);
    t.reflectance[i][1] = static_cast<std::uint16_t>(words[at] >> 16);
  }
  return loaded;
}

}  // namespace erp::tlm_model
