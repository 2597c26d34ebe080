#pragma once
// The float renderer's inner loops over a row of ray columns, in portable SIMD (Highway, the
// widest vectors this CPU has, chosen at run time). Each does in vectors exactly the float
// operations the scalar definition beside it in the comment does, in the same order.

#include <cstddef>

namespace erp {

// The slice's voxel row `in` interpolated along x at each ray column:
// out[c] = in[index[c]] + frac[c] * (in[index[c] + 1] - in[index[c]]).
void interpolate_row(const float* in, const int* index, const float* frac, float* out,
                     std::size_t n);

// Each sample of a ray row between two interpolated voxel rows,
// value[c] = top[c] + fy * (bottom[c] - top[c]), and whether the transfer function can make it
// anything but transparent: f = value[c] * scale lies in [lo[k], hi[k]) for some k < ranges.
// Lists those columns in `visible` (ascending) and returns how many.
std::size_t sample_row(const float* top, const float* bottom, float fy, float scale,
                       const float* lo, const float* hi, int ranges, float* value, int* visible,
                       std::size_t n);

// The transfer function at a batch of samples: for k < n, v = value[columns[k]],
// f = v * (entries - 1), i = clamp(int(f), 0, entries - 2), t = f - i, and each channel
// p[i] + t * (p[i + 1] - p[i]) of the RGBA table (4 floats per entry) into r, g, b, a[k].
void lookup_colours(const float* table, int entries, const float* value, const int* columns,
                    std::size_t n, float* r, float* g, float* b, float* a);

// The gradient at a batch of samples of one ray row, bilinear like the sample between the
// gradients of the four voxels around it. Sample k is at column c = columns[k]: voxel x_index[c]
// with weight x_frac[c], in voxel row y with weight fy. At voxel (x, y), with neighbours
// clamped to the slice (x0 = max(x - 1, 0), x1 = min(x + 1, nx - 1), y0, y1 alike):
//   g = ((here[y][x1] - here[y][x0]) * scale_x[x1 - x0], (here[y1][x] - here[y0][x]) *
//        scale_y[y1 - y0], (after[y][x] - before[y][x]) * scale_z);
// then top = g00 + fx * (g10 - g00), bottom = g01 + fx * (g11 - g01), top + fy * (bottom - top).
struct GradientSlices {
  const float *before = nullptr, *here = nullptr, *after = nullptr;  // z - 1, z, z + 1
  int nx = 0, ny = 0;
  float scale_x[3] = {0, 0, 0}, scale_y[3] = {0, 0, 0}, scale_z = 0;  // by steps 1 or 2
};
void gradient_samples(const GradientSlices& s, int y, float fy, const int* x_index,
                      const float* x_frac, const int* columns, std::size_t n, float* gx, float* gy,
                      float* gz);

// Phong shading of a batch of samples, given as arrays: the gradient (gx, gy, gz) and the
// transfer function's colour (r, g, b) and opacity (a) at each; r, g, b are replaced by the
// shaded colour premultiplied by a. Per sample, with the light direction l:
//   length = sqrt(gx*gx + gy*gy + gz*gz), fade = min(1, length / gradient_fade),
//   ndotl = length > 0 ? |gx*lx + gy*ly + gz*lz| / length : 0,
//   shade = ambient + diffuse * (ndotl + (1 - ndotl) * (1 - fade)),
//   highlight = specular * pow(ndotl, shininess) * fade,
//   r = min(1, r * shade + highlight) * a (and g, b alike).
// Unshaded (phong false): r = min(1, r) * a. The vector pow is exp(shininess * log(ndotl)),
// within a few ulp of std::pow.
struct ShadeParams {
  bool phong = true;
  float ambient = 0, diffuse = 0, specular = 0, shininess = 1, gradient_fade = 1;
  float lx = 0, ly = 0, lz = 0;
};
void shade_samples(const ShadeParams& p, const float* gx, const float* gy, const float* gz,
                   float* r, float* g, float* b, const float* a, std::size_t n);

}  // namespace erp
