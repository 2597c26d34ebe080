#include "reference/oiio_plugin.h"

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <string>

extern "C" int erp_oiio_can_write(const char* path) {
  return OIIO::ImageOutput::create(path) ? 1 : 0;
}

extern "C" int erp_oiio_write(const char* path, int w, int h, int channels, int float_pixels,
                              const void* pixels, char* error, int error_size) {
  auto out = OIIO::ImageOutput::create(path);
  std::string why = "unknown image format";
  if (out) {
    const OIIO::TypeDesc type = float_pixels ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(w, h, channels, type);
    bool ok = out->open(path, spec);
    if (ok) ok = out->write_image(type, pixels);
    ok = out->close() && ok;
    if (ok) return 0;
    why = out->geterror();
  }
  std::strncpy(error, why.c_str(), static_cast<std::size_t>(error_size) - 1);
  error[error_size - 1] = '\0';
  return 1;
}
