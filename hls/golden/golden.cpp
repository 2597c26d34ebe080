#include "golden.h"

#include "ray_row_sampler.h"
#include "ray_row_shader.h"

namespace erp::hw {
namespace {

// First and last index with in_volume set; positions rise with the index, so it is one run.
void in_volume_run(const std::vector<AxisPosition>& p, int& first, int& last) {
  first = 0;
  last = -1;
  const int n = static_cast<int>(p.size());
  while (first < n && !p[first].in_volume) ++first;
  last = first - 1;
  while (last + 1 < n && p[last + 1].in_volume) ++last;
}

}  // namespace

void prepare_slice(const RegionRegisters& region, const AxisStepper& sx, const AxisStepper& sy,
                   const Formats& f, int z, SliceWork& work) {
  work.z = z;
  work.x.resize(region.x.count);
  work.y.resize(region.y.count);
  step_axis(region.step_x, sx, f, work.x.data());
  step_axis(region.step_y, sy, f, work.y.data());
  find_in_volume_window(work);
}

void find_in_volume_window(SliceWork& work) {
  in_volume_run(work.x, work.x_first, work.x_last);
  in_volume_run(work.y, work.y_first, work.y_last);
  if (work.x_last < work.x_first || work.y_last < work.y_first) {
    work.x_last = work.x_first - 1;
    work.y_last = work.y_first - 1;
  }
}

void gradient_rows(const VoxelMemory& v, int z, int row_begin, int row_end, SliceWork& work) {
  const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
  const std::uint16_t* here = v.slice(z);
  const std::uint16_t* before = v.slice(z > 0 ? z - 1 : z);
  const std::uint16_t* after = v.slice(z < nz - 1 ? z + 1 : z);
  const bool z_border = z == 0 || z == nz - 1;
  // gradient_component() of every voxel, one component a loop over the row so that each
  // vectorises: the x borders (one-sided) apart, y and z the same for the whole row.
gradient_y:
  for (int y = row_begin; y < row_end; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * nx;
    const std::uint16_t* r = here + row;
    const std::uint16_t* r0 = here + static_cast<std::size_t>(y > 0 ? y - 1 : y) * nx;
    const std::uint16_t* r1 = here + static_cast<std::size_t>(y < ny - 1 ? y + 1 : y) * nx;
    const std::uint16_t* b = before + row;
    const std::uint16_t* a = after + row;
    std::int32_t* gx = work.gx.data() + row;
    std::int32_t* gy = work.gy.data() + row;
    std::int32_t* gz = work.gz.data() + row;
    const bool y_border = y == 0 || y == ny - 1;
    gx[0] = gradient_component(r[0], r[nx > 1 ? 1 : 0], true);
  gradient_x:
    for (int x = 1; x < nx - 1; ++x) gx[x] = gradient_component(r[x - 1], r[x + 1], false);
    if (nx > 1) gx[nx - 1] = gradient_component(r[nx - 2], r[nx - 1], true);
  gradient_yz:
    for (int x = 0; x < nx; ++x) {
      gy[x] = gradient_component(r0[x], r1[x], y_border);
      gz[x] = gradient_component(b[x], a[x], z_border);
    }
  }
}

long long composite_rows(const FrameRegisters& regs, const ShaderTables& tables,
                         const RegionRegisters& region, const VoxelMemory& volume,
                         const SliceWork& work, int row_begin, int row_end, Rgba16* buffer,
                         const std::uint32_t* in_front, const AlphaRuns& alpha,
                         StageRecord* record) {
  const Formats& f = regs.formats;
  const int nx = volume.dims[0], ny = volume.dims[1];
  const std::uint16_t* slice = volume.slice(work.z);
  const bool f2b = in_front != nullptr;
  const int first = work.x_first, columns = static_cast<int>(work.columns());
  // C simulation takes each row in two passes: every ray's sample, then shading and compositing
  // of the visible ones only, in the same ray order. The arithmetic is the kernels' own; only
  // the data-dependent branch per sample goes. Per thread, as row bands run concurrently.
  thread_local std::vector<std::int32_t> rays, samples, visible, tap_index, tap_weight,
      active_index, active_weight, shade_sample_in, shade_gradient[3];
  thread_local std::vector<std::uint32_t> shade_colour[4];
  rays.resize(columns);
  samples.resize(columns);
  visible.resize(columns);
  tap_index.resize(columns);
  tap_weight.resize(columns);
  active_index.resize(columns);
  active_weight.resize(columns);
composite_x_taps:
  for (int k = 0; k < columns; ++k) {
    const AxisTap tx = axis_tap(work.x[first + k].weighted, nx, f);
    tap_index[k] = tx.index;
    tap_weight[k] = tx.weight;
  }
  long long taken = 0;
  // Back to front every ray of a row samples: ray n is column n.
composite_ray_loop:
  for (int k = 0; k < columns && !f2b; ++k) rays[k] = k;
composite_row_loop:
  for (int row = row_begin; row < row_end; ++row) {
    const int ky = work.y_first + row;
    const AxisTap ty = axis_tap(work.y[ky].weighted, ny, f);
    const std::size_t ray_row = static_cast<std::size_t>(ky) * region.x.count + first;
    const std::uint16_t* top = slice + static_cast<std::size_t>(ty.index) * nx;
    // Front to back, rays past the termination opacity take no sample: their taps are left
    // out of the row's. Back to front every ray samples, with the slice's taps as they are.
    int active = columns;
    const std::int32_t* index = tap_index.data();
    const std::int32_t* weight = tap_weight.data();
    if (f2b) {
      active = static_cast<int>(live_ray_taps(
          in_front + ray_row, buffer + ray_row, regs.termination_opacity, f, tap_index.data(),
          tap_weight.data(), rays.data(), active_index.data(), active_weight.data(), columns));
      index = active_index.data(), weight = active_weight.data();
    }
    // The sampler's bilinear on every active ray, and the visible ones listed (transparent:
    // nothing to shade or add): the kernel's arithmetic, vector-wide (ray_row_sampler.h).
    const int shaded = static_cast<int>(sample_ray_row(top, nx, index, weight, ty.weight,
                                                       f.weight_bits, tables.rgba, alpha,
                                                       samples.data(), visible.data(), active));
    taken += active;
    if (record) {
      for (int n = 0; n < active; ++n) {
        record->slices.back().requests.push_back(
            {work.x[first + rays[n]].weighted, work.y[ky].weighted});
        record->slices.back().samples.push_back(static_cast<std::uint16_t>(samples[n]));
      }
    }
    // Phong shading of the row's visible samples as one batch (ray_row_shader.h): their
    // interpolated gradients first, then the shader's integers vector-wide.
    const bool phong = regs.shader.phong;
    if (phong) {
      shade_sample_in.resize(shaded);
      for (auto* v : {&shade_gradient[0], &shade_gradient[1], &shade_gradient[2]})
        v->resize(shaded);
      for (auto& c : shade_colour) c.resize(shaded);
      const std::int32_t* g[3] = {work.gx.data(), work.gy.data(), work.gz.data()};
    composite_gradient_loop:
      for (int v = 0; v < shaded; ++v) {
        const int n = visible[v];
        const std::size_t at = static_cast<std::size_t>(ty.index) * nx + tap_index[rays[n]];
        const std::int32_t wx = tap_weight[rays[n]];
        for (int c = 0; c < 3; ++c) {
          shade_gradient[c][v] = sample_gradient(g[c][at], g[c][at + 1], g[c][at + nx],
                                                 g[c][at + nx + 1], wx, ty.weight, f);
        }
        shade_sample_in[v] = samples[n];
      }
      ShadeBatch batch;
      batch.sample = shade_sample_in.data();
      for (int c = 0; c < 3; ++c) batch.gradient[c] = shade_gradient[c].data();
      for (int c = 0; c < 4; ++c) batch.colour[c] = shade_colour[c].data();
      shade_ray_row(batch, tables, regs.shader, f, static_cast<std::size_t>(shaded));
    }
  composite_shade_loop:
    for (int v = 0; v < shaded; ++v) {
#pragma HLS PIPELINE II = 1
      const int n = visible[v];
      const std::size_t ray = ray_row + rays[n];
      const std::uint32_t sample = static_cast<std::uint32_t>(samples[n]);
      const std::int32_t flat[3] = {0, 0, 0};
      const Rgba16 colour = phong ? Rgba16{shade_colour[0][v], shade_colour[1][v],
                                           shade_colour[2][v], shade_colour[3][v]}
                                  : shade_sample(sample, flat, tables, regs.shader, f);
      const Rgba16 partial = buffer[ray];
      if (f2b) {
        buffer[ray] = composite_f2b(buffer[ray], colour, f);
      } else {
        buffer[ray] = composite_b2f(buffer[ray], colour, f);
      }
      if (record) {
        ShaderRequest q;
        q.sample = static_cast<std::uint16_t>(sample);
        for (int c = 0; c < 3; ++c) q.gradient[c] = phong ? shade_gradient[c][v] : 0;
        record->shader_in.push_back(q);
        record->shader_out.push_back(colour);
        if (!f2b) {
          record->compositor_in.push_back({colour, partial});
          record->compositor_out.push_back(buffer[ray]);
        }
      }
    }
  }
  return taken;
}

}  // namespace erp::hw
