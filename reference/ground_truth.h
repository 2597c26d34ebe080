#pragma once
// The ground truth the slice-order methods are measured against: an image-order ray caster,
// written apart from the plan (no regions, lattices, merges or warp). K x K rays per pixel, each
// sampled where it crosses every slice plane of the major axis (so the opacity per sample is
// the same per-slice model as ER's), classified, shaded and composited as the renderer does,
// then a box filter per pixel. Slow by design: it takes K^2 rays per pixel where ER takes about
// one ray per voxel.

#include <functional>
#include <vector>

#include "reference/image.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/thread_pool.h"

namespace erp {

struct GroundTruthOptions {
  int rays_per_pixel = 0;  // K; 0: the smallest K that puts 2 rays per voxel on every slice
  Shading shading = Shading::kPhong;
  PhongParams phong;
  // Called now and then from the rendering threads (one at a time) with the fraction done.
  std::function<void(double)> progress;
};

struct GroundTruth {
  Image image;
  int rays_per_pixel = 0;
  int major_axis = 2;      // index axis the slice planes are perpendicular to
  bool increasing = true;  // slices visited in increasing index from the eye
  long long rays = 0, samples = 0;
  std::vector<long long> samples_per_slice;  // by slice index along the major axis
  // Per pixel (row-major): the mean, over its rays that get there, of the slice index along the
  // major axis where a ray's opacity first reaches 1/2; -1 where none does.
  std::vector<float> depth_slice;
  double seconds = 0;
};

// The axis of the slice planes: among the axes whose slab the eye (index units) is outside of,
// the one most parallel to the view direction. Throws InputError when the eye is inside.
int ground_truth_major_axis(const Scene& scene);

// The smallest K giving rays at most half a voxel apart on every slice a ray samples.
int ground_truth_rays_per_pixel(const Scene& scene);

GroundTruth render_ground_truth(const Scene& scene, const GroundTruthOptions& options,
                                ThreadPool& pool);

}  // namespace erp
