#include "reference/image.h"

#include <dlfcn.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reference/error.h"
#include "reference/oiio_plugin.h"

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

namespace {

// liberp_oiio.so, opened on first use: beside the executable, else where the build put it.
struct OiioPlugin {
  decltype(&erp_oiio_can_write) can_write = nullptr;
  decltype(&erp_oiio_write) write = nullptr;
  std::string error;
};

const OiioPlugin& oiio() {
  static const OiioPlugin plugin = [] {
    OiioPlugin p;
    std::string here;
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
      here.assign(self, static_cast<std::size_t>(n));
      here = here.substr(0, here.find_last_of('/') + 1);
    }
    void* handle = nullptr;
    for (const std::string& candidate : {here + "liberp_oiio.so", std::string(ERP_OIIO_PLUGIN)}) {
      handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
    }
    if (!handle) {
      p.error = "the OpenImageIO plugin liberp_oiio.so is missing (" + std::string(dlerror()) + ")";
      return p;
    }
    p.can_write = reinterpret_cast<decltype(p.can_write)>(dlsym(handle, "erp_oiio_can_write"));
    p.write = reinterpret_cast<decltype(p.write)>(dlsym(handle, "erp_oiio_write"));
    if (!p.can_write || !p.write) p.error = "liberp_oiio.so lacks its entry points";
    return p;
  }();
  return plugin;
}

bool is_png(const std::string& ext) { return ext == ".png"; }

// 8-bit RGB through libpng, the file written at `path`; a message on failure.
std::string write_png(const std::string& path, const std::vector<unsigned char>& rgb, int w,
                      int h) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return "cannot create the file";
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::string why;
  if (!png || !info) {
    why = "libpng cannot start";
  } else if (setjmp(png_jmpbuf(png))) {
    why = "libpng failed to write";
  } else {
    png_init_io(png, file);
    // Fast deflate: zlib's default level costs as much as a small render, and on rendered
    // frames level 1 writes files within a few percent of its size.
    png_set_compression_level(png, 1);
    png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h; ++y) {
      png_write_row(png, &rgb[static_cast<std::size_t>(y) * w * 3]);
    }
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  if (std::fclose(file) != 0 && why.empty()) why = "cannot finish the file";
  return why;
}

}  // namespace

void check_image_writable(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext.empty()) {
    throw InputError("output image '" + path + "' has no extension to choose a format by");
  }
  if (is_png(ext)) return;
  const OiioPlugin& plugin = oiio();
  if (!plugin.error.empty()) throw InputError("cannot write '" + path + "': " + plugin.error);
  if (!plugin.can_write(path.c_str())) {
    throw InputError("OpenImageIO cannot write '" + path + "' (unknown image format '" + ext +
                     "')");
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
  std::string why;
  if (is_png(ext)) {
    why = write_png(temp, to_rgb8(image), image.width, image.height);
  } else {
    char error[512] = {0};
    int failed = 0;
    if (is_float_format(ext)) {
      std::vector<float> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
      for (std::size_t i = 0; i < rgb.size() / 3; ++i) {
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = image.rgba[i * 4 + c];
      }
      failed = oiio().write(temp.c_str(), image.width, image.height, 3, 1, rgb.data(), error,
                            sizeof error);
    } else {
      const auto rgb = to_rgb8(image);
      failed = oiio().write(temp.c_str(), image.width, image.height, 3, 0, rgb.data(), error,
                            sizeof error);
    }
    if (failed) why = error[0] ? error : "OpenImageIO failed";
  }
  if (!why.empty()) {
    std::replace(why.begin(), why.end(), '\n', ' ');
    std::remove(temp.c_str());
    throw InputError("cannot write image '" + path + "': " + why);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError("cannot move the finished image into place at '" + path + "'");
  }
}

std::vector<double> grey_differences(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("grey_differences: image sizes differ");
  }
  const auto qa = to_rgb8(a), qb = to_rgb8(b);
  // ITU-R BT.601 luma of pixel p of an 8-bit RGB image.
  auto grey = [](const std::vector<unsigned char>& rgb, std::size_t p) {
    return 0.299 * rgb[3 * p] + 0.587 * rgb[3 * p + 1] + 0.114 * rgb[3 * p + 2];
  };
  std::vector<double> d(qa.size() / 3);
  for (std::size_t p = 0; p < d.size(); ++p) d[p] = std::fabs(grey(qa, p) - grey(qb, p));
  return d;
}

Image grey_difference_image(const Image& a, const Image& b, double gain) {
  const std::vector<double> d = grey_differences(a, b);
  Image out(a.width, a.height);
  for (std::size_t p = 0; p < d.size(); ++p) {
    const float shown = static_cast<float>(std::min(1.0, d[p] / 255.0 * gain));
    float* px = &out.rgba[p * 4];
    px[0] = px[1] = px[2] = shown;
    px[3] = 1;
  }
  return out;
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
  double max_grey = 0, sum_grey = 0;
  std::size_t max_grey_at = 0;
  const std::vector<double> grey = grey_differences(a, b);
  for (std::size_t p = 0; p < pixels; ++p) {
    const double grey_difference = grey[p];
    sum_grey += grey_difference;
    if (grey_difference > max_grey) max_grey = grey_difference, max_grey_at = p;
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
  r.max_grey = max_grey;
  r.mean_grey = pixels > 0 ? sum_grey / static_cast<double>(pixels) : 0;
  r.max_grey_x = static_cast<int>(max_grey_at % static_cast<std::size_t>(a.width));
  r.max_grey_y = static_cast<int>(max_grey_at / static_cast<std::size_t>(a.width));
  return r;
}

double psnr_db(double sum_squared, double count) {
  if (sum_squared == 0 || count == 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 * count / sum_squared);
}

}  // namespace erp
