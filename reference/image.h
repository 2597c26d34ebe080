#pragma once

#include <string>
#include <vector>

#include "reference/large_pages.h"

namespace erp {

// An RGBA float image, premultiplied over black, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  UninitialisedLargeVector<float> rgba;  // 4 floats per pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0.0f) {}
  // Pixels left unset, for an image whose every pixel is written next (by rows over threads).
  static Image unset(int w, int h) {
    Image image;
    image.width = w, image.height = h;
    image.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    return image;
  }
  float* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

// Throws InputError unless OpenImageIO can write a file with this name's extension.
void check_image_writable(const std::string& path);

// Writes RGB through OpenImageIO, the format chosen by extension. Float formats (.exr, .hdr,
// .pfm) keep the floats; others are quantised to 8 bits as round(clamp(c) * 255). The file
// appears complete or not at all (written beside it, then renamed).
void write_image(const std::string& path, const Image& image);

// 8-bit quantisation used for every 8-bit output and for 8-bit error figures.
std::vector<unsigned char> to_rgb8(const Image& image);

struct ImageDifference {
  double psnr_db = 0;   // over the RGB 8-bit images, peak 255; infinity when identical
  int max_abs = 0;      // largest 8-bit channel difference
  double mean_abs = 0;  // in 8-bit levels
  // The same PSNR over covered pixels only (alpha > 0 in either image), so an empty background
  // does not dilute the error; and how many pixels that is.
  double covered_psnr_db = 0;
  long long covered_pixels = 0;
  // The paper's metric (its Figure 8): the largest difference of grey levels out of 256, grey
  // = 0.299 R + 0.587 G + 0.114 B of the 8-bit images (ITU-R BT.601), and the pixel where it is.
  double max_grey = 0, mean_grey = 0;
  int max_grey_x = 0, max_grey_y = 0;
};
ImageDifference compare_rgb8(const Image& a, const Image& b);

// That grey-level difference per pixel, row-major, in levels of 256.
std::vector<double> grey_differences(const Image& a, const Image& b);

// The same as an opaque grey image, times `gain` (clamped), to show.
Image grey_difference_image(const Image& a, const Image& b, double gain);

// PSNR of a mean squared error of 8-bit levels over `count` values (infinity for 0 error).
double psnr_db(double sum_squared, double count);

}  // namespace erp
