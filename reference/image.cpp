#include "reference/image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reference/error.h"

namespace erp {
namespace {

std::string extension_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_float_format(const std::string& ext) {
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

// Same directory and extension, so the format is the same and rename() is atomic.
std::string partial_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + base + ".partial" + extension_of(path);
}

}  // namespace

void check_image_writable(const std::string& path) {
  if (extension_of(path).empty()) {
    throw InputError("output image '" + path + "' has no extension to choose a format by");
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    throw InputError("OpenImageIO cannot write '" + path + "' (unknown image format '" +
                     extension_of(path) + "')");
  }
}

std::vector<unsigned char> to_rgb8(const Image& image) {
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  std::vector<unsigned char> out(n * 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const float v = std::clamp(image.rgba[i * 4 + c], 0.0f, 1.0f);
      out[i * 3 + c] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
  }
  return out;
}

void write_image(const std::string& path, const Image& image) {
  check_image_writable(path);
  const std::string ext = extension_of(path);
  const std::string temp = partial_name(path);
  auto out = OIIO::ImageOutput::create(path);
  const bool floats = is_float_format(ext);
  OIIO::ImageSpec spec(image.width, image.height, 3,
                       floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  bool ok = out->open(temp, spec);
  if (ok) {
    if (floats) {
      std::vector<float> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
      for (std::size_t i = 0; i < rgb.size() / 3; ++i) {
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = image.rgba[i * 4 + c];
      }
      ok = out->write_image(OIIO::TypeDesc::FLOAT, rgb.data());
    } else {
      const auto rgb = to_rgb8(image);
      ok = out->write_image(OIIO::TypeDesc::UINT8, rgb.data());
    }
    ok = out->close() && ok;
  }
  if (!ok) {
    std::string why = out->geterror();
    std::replace(why.begin(), why.end(), '\n', ' ');
    std::remove(temp.c_str());
    throw InputError("cannot write image '" + path + "': " + why);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError("cannot move the finished image into place at '" + path + "'");
  }
}

ImageDifference compare_rgb8(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("compare_rgb8: image sizes differ");
  }
  const auto qa = to_rgb8(a), qb = to_rgb8(b);
  double sum_sq = 0, sum_abs = 0, covered_sq = 0;
  int max_abs = 0;
  long long covered = 0;
  const std::size_t pixels = qa.size() / 3;
  for (std::size_t p = 0; p < pixels; ++p) {
    const bool is_covered = a.rgba[p * 4 + 3] > 0 || b.rgba[p * 4 + 3] > 0;
    covered += is_covered ? 1 : 0;
    for (std::size_t i = p * 3; i < p * 3 + 3; ++i) {
      const int d = std::abs(static_cast<int>(qa[i]) - static_cast<int>(qb[i]));
      sum_sq += static_cast<double>(d) * d;
      if (is_covered) covered_sq += static_cast<double>(d) * d;
      sum_abs += d;
      max_abs = std::max(max_abs, d);
    }
  }
  ImageDifference r;
  r.psnr_db = psnr_db(sum_sq, static_cast<double>(qa.size()));
  r.max_abs = max_abs;
  r.mean_abs = sum_abs / static_cast<double>(qa.size());
  r.covered_pixels = covered;
  r.covered_psnr_db = psnr_db(covered_sq, 3.0 * static_cast<double>(covered));
  return r;
}

double psnr_db(double sum_squared, double count) {
  if (sum_squared == 0 || count == 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 * count / sum_squared);
}

}  // namespace erp
