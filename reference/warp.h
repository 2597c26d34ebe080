#pragma once

#include <array>

#include "reference/image.h"
#include "reference/plan.h"
#include "reference/ray_buffer.h"
#include "reference/thread_pool.h"
#include "reference/view.h"

namespace erp {

// Row-major 3x3 homography from an output pixel (px + 1/2, py + 1/2, 1) to homogeneous baseplane
// pixel coordinates (i, j, w): the pixel's ray from the eye meets slice z = 0 at baseplane pixel
// (i / w, j / w); w <= 0 means the ray never reaches the baseplane.
using Homography = std::array<double, 9>;
Homography baseplane_homography(const RenderPlan& plan, const Camera& camera);

// The final image: each pixel samples the baseplane through the homography with a tent filter,
// bilinear where the baseplane is as coarse as the image or coarser, widened to the pixel's
// footprint where it is denser (oversampling's baseplane); rays off the baseplane are empty.
Image warp_to_image(const RayBuffer& baseplane, const RenderPlan& plan, const Camera& camera,
                    ThreadPool& pool);

// The baseplane as an image (one pixel per ray), for --baseplane.
Image baseplane_image(const RayBuffer& baseplane);

}  // namespace erp
