#include "host/registers.h"

#include <algorithm>
#include <cmath>

#include "reference/error.h"

namespace erp::host {

void check_formats(const hw::Formats& f) {
  for (const hw::FormatField& field : hw::kFormatFields) {
    const int v = f.*field.member;
    if (v < field.min || v > field.max) {
      throw InputError("format " + std::string(field.name) + " = " + std::to_string(v) +
                       " is outside [" + std::to_string(field.min) + ", " +
                       std::to_string(field.max) + "]");
    }
  }
  if (f.position_frac_bits <= f.weight_bits) {
    throw InputError("format position_frac_bits must exceed weight_bits");
  }
  if (f.gradient_frac_bits > 2 * f.weight_bits) {
    throw InputError("format gradient_frac_bits must not exceed 2 * weight_bits");
  }
}

std::int64_t to_fixed(double x, int frac_bits) { return std::llround(std::ldexp(x, frac_bits)); }

namespace {

std::int64_t to_fraction(double x, int bits) {
  return std::clamp<std::int64_t>(to_fixed(x, bits), 0, (std::int64_t{1} << bits) - 1);
}

}  // namespace

hw::AxisRegisters axis_registers(double eye, const Lattice& lattice, double e, double depth,
                                 int first_slice, int direction, int voxels, int frac_bits) {
  hw::AxisRegisters r;
  const double from_eye = lattice.offset + lattice.lo - eye;  // first ray at depth `depth`
  const double scale = (first_slice + e) / depth;
  r.first_position = to_fixed(eye + from_eye * scale, frac_bits);
  r.first_spacing = to_fixed(scale, frac_bits);
  r.position_step = to_fixed(direction * from_eye / depth, frac_bits);
  r.spacing_step = to_fixed(direction / depth, frac_bits);
  r.rays = lattice.count();
  r.voxels = voxels;
  return r;
}

hw::FrameRegisters make_registers(const RenderPlan& plan, const Camera& camera,
                                  const RenderOptions& options, const hw::Formats& f) {
  check_formats(f);
  hw::FrameRegisters regs;
  regs.formats = f;
  for (int a = 0; a < 3; ++a) {
    regs.dims[a] = plan.dims[a];
    regs.axis[a] = plan.frame.axis[a];
    regs.flip[a] = plan.frame.flip[a];
  }
  regs.front_to_back = options.order == Order::kFrontToBack;
  regs.termination_opacity =
      static_cast<std::uint32_t>(to_fraction(options.termination_opacity, f.accum_bits));
  const int direction = regs.front_to_back ? 1 : -1;
  for (const Region& r : plan.regions) {
    hw::RegionRegisters rr;
    rr.slice_first = r.slice_first;
    rr.slice_last = r.slice_last;
    rr.x = {r.x.lo, r.x.count()};
    rr.y = {r.y.lo, r.y.count()};
    rr.shift_x = r.continuation_shift_x;
    rr.shift_y = r.continuation_shift_y;
    const int first = regs.front_to_back ? r.slice_first : r.slice_last;
    rr.step_x = axis_registers(plan.eye.x, r.x, plan.e, r.depth, first, direction, plan.dims[0],
                               f.position_frac_bits);
    rr.step_y = axis_registers(plan.eye.y, r.y, plan.e, r.depth, first, direction, plan.dims[1],
                               f.position_frac_bits);
    regs.regions.push_back(rr);
  }
  hw::ShaderRegisters& s = regs.shader;
  s.phong = options.shading == Shading::kPhong;
  const Vec3 light = normalized(plan.frame.direction_to_render(-1.0 * camera.forward));
  const double min_spacing = std::min({plan.spacing[0], plan.spacing[1], plan.spacing[2]});
  for (int a = 0; a < 3; ++a) {
    s.light[a] = static_cast<std::int32_t>(to_fixed(light[a], hw::kLightFracBits));
    s.anisotropy[a] =
        static_cast<std::int32_t>(to_fixed(min_spacing / plan.spacing[a], hw::kAnisotropyFracBits));
  }
  // The fixed gradient is 2 * (2^voxel_bits - 1) * 2^gradient_frac_bits * min spacing times
  // the physical one, so the fade length scales the same way.
  s.fade_reciprocal = hw::fade_reciprocal_of(std::max<std::int64_t>(
      1, to_fixed(options.phong.gradient_fade * 2.0 * ((1 << f.voxel_bits) - 1) * min_spacing,
                  f.gradient_frac_bits)));
  return regs;
}

std::unique_ptr<hw::ShaderTables> make_tables(const TransferFunction& tf, const PhongParams& phong,
                                              const hw::Formats& f) {
  auto t = std::make_unique<hw::ShaderTables>();
  const int entries = 1 << f.voxel_bits;
  for (int i = 0; i < entries; ++i) {
    const Rgba c = tf.lookup(static_cast<float>(static_cast<double>(i) / (entries - 1)));
    t->rgba[i][0] = static_cast<std::uint16_t>(to_fraction(c.r, f.colour_bits));
    t->rgba[i][1] = static_cast<std::uint16_t>(to_fraction(c.g, f.colour_bits));
    t->rgba[i][2] = static_cast<std::uint16_t>(to_fraction(c.b, f.colour_bits));
    t->rgba[i][3] = static_cast<std::uint16_t>(to_fraction(c.a, f.alpha_bits));
  }
  const int normals = 1 << f.normal_bits;
  for (int i = 0; i < normals; ++i) {
    const double x = static_cast<double>(i) / (normals - 1);
    t->reflectance[i][0] = static_cast<std::uint16_t>(
        to_fraction(phong.ambient + phong.diffuse * x, f.reflectance_bits));
    t->reflectance[i][1] = static_cast<std::uint16_t>(
        to_fraction(phong.specular * std::pow(x, phong.shininess), f.reflectance_bits));
  }
  return t;
}

namespace {

std::uint16_t voxel_word(float windowed_value, const hw::Formats& f) {
  return static_cast<std::uint16_t>(
      std::lround(windowed_value * static_cast<double>((1 << f.voxel_bits) - 1)));
}

}  // namespace

namespace {

// The word of every code: windowed, then rounded to voxel_bits.
std::vector<std::uint16_t> word_table(const std::vector<float>& intensity, const hw::Formats& f) {
  std::vector<std::uint16_t> words(intensity.size());
  std::transform(intensity.begin(), intensity.end(), words.begin(),
                 [&](float v) { return voxel_word(v, f); });
  return words;
}

template <typename T>
void map_codes(const std::uint8_t* bytes, std::size_t n, const std::uint16_t* words,
               std::uint16_t* out) {
  const T* codes = reinterpret_cast<const T*>(bytes);
  for (std::size_t i = 0; i < n; ++i) out[i] = words[codes[i]];
}

void map_codes(VoxelType type, const std::uint8_t* bytes, std::size_t n,
               const std::vector<std::uint16_t>& words, std::uint16_t* out) {
  const std::uint16_t* w = words.data() - code_min(type);
  if (type == VoxelType::kUint8) {
    map_codes<std::uint8_t>(bytes, n, w, out);
  } else if (type == VoxelType::kUint16) {
    map_codes<std::uint16_t>(bytes, n, w, out);
  } else {
    map_codes<std::int16_t>(bytes, n, w, out);
  }
}

}  // namespace

hw::VoxelMemory quantise_index_volume(const Volume& volume, Window window, const hw::Formats& f) {
  check_window(window);
  hw::VoxelMemory m;
  for (int a = 0; a < 3; ++a) m.dims[a] = volume.dims[a];
  m.words.resize(volume.voxel_count());
  map_codes(volume.type, volume.bytes.data(), volume.voxel_count(),
            word_table(window_table(volume, window), f), m.words.data());
  return m;
}

SliceRing::SliceRing(const RenderVolume& volume, const hw::Formats& formats)
    : volume_(volume), words_(word_table(volume.table(), formats)) {
  for (int a = 0; a < 3; ++a) memory_.dims[a] = volume.dims[a];
  memory_.resident_slices = 3;
  memory_.words.resize(static_cast<std::size_t>(3) * volume.dims[0] * volume.dims[1]);
}

void SliceRing::hold(int z, bool neighbours, ThreadPool* pool) {
  hold_except(z, neighbours, -1, pool);
}

void SliceRing::hold_except(int z, bool neighbours, int later, ThreadPool* pool) {
  for (int s = neighbours ? z - 1 : z; s <= (neighbours ? z + 1 : z); ++s) {
    if (s < 0 || s >= volume_.dims[2] || holds(s) || s == later) continue;
    if (pool) {
      pool->parallel_for(volume_.dims[1], [&](long long begin, long long end, int) {
        quantise_rows(s, static_cast<int>(begin), static_cast<int>(end));
      });
    } else {
      quantise_rows(s, 0, volume_.dims[1]);
    }
    mark_held(s);
  }
}

void SliceRing::quantise_rows(int z, int row_begin, int row_end) {
  const std::size_t nx = static_cast<std::size_t>(volume_.dims[0]);
  const std::size_t code_bytes = voxel_bytes(volume_.type());
  map_codes(volume_.type(), volume_.slice_bytes(z) + row_begin * nx * code_bytes,
            (row_end - row_begin) * nx, words_, memory_.slice(z) + row_begin * nx);
}

hw::VoxelMemory quantise_volume(const RenderVolume& volume, const hw::Formats& f) {
  hw::VoxelMemory m;
  for (int a = 0; a < 3; ++a) m.dims[a] = volume.dims[a];
  const std::size_t n = static_cast<std::size_t>(volume.dims[0]) * volume.dims[1];
  m.words.resize(n * volume.dims[2]);
  const std::vector<std::uint16_t> words = word_table(volume.table(), f);
  for (int z = 0; z < volume.dims[2]; ++z) {
    map_codes(volume.type(), volume.slice_bytes(z), n, words, &m.words[z * n]);
  }
  return m;
}

}  // namespace erp::host
