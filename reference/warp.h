#pragma once

#include <array>
#include <string>

#include "reference/image.h"
#include "reference/plan.h"
#include "reference/ray_buffer.h"
#include "reference/thread_pool.h"
#include "reference/view.h"

namespace erp {

// Row-major 3x3 homography from output pixel (px, py, 1), the ray through its centre, to
// homogeneous baseplane pixel coordinates (i, j, w): that ray meets slice z = 0 at baseplane
// pixel (i / w, j / w); w <= 0 means the ray never reaches the baseplane.
using Homography = std::array<double, 9>;
Homography baseplane_homography(const RenderPlan& plan, const Camera& camera);

// The filter between the baseplane and the image, centred where the pixel's ray meets it:
// kFootprintTent, a tent of radius max(1, the pixel's footprint on the baseplane) per axis
// (bilinear where the baseplane is as coarse as the image, widened where it is denser, as
// oversampling's is); kBilinear, a tent of radius 1 always; kGaussian, exp(-d^2 / (2 s^2)) with
// s = half that footprint radius, cut at 3 s. Rays off the baseplane count as empty.
enum class WarpFilter { kFootprintTent, kBilinear, kGaussian };
WarpFilter parse_warp_filter(const std::string& name);
const char* warp_filter_name(WarpFilter filter);

Image warp_to_image(const RayBuffer& baseplane, const RenderPlan& plan, const Camera& camera,
                    ThreadPool& pool, WarpFilter filter = WarpFilter::kFootprintTent);

// The baseplane as an image (one pixel per ray), for --baseplane.
Image baseplane_image(const RayBuffer& baseplane);

}  // namespace erp
