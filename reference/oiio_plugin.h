#pragma once
// The C interface of liberp_oiio.so, the OpenImageIO plugin: every image format but PNG goes
// through it. OpenImageIO 2.4 as Debian builds it brings about 260 shared libraries with it
// (OpenCV, FFmpeg, GDAL, ...), 0.35 s and 130 MB before main() on this machine, so a render that
// writes a PNG does not load it; this plugin is opened the first time another format is asked
// for.

extern "C" {
// 1 if OpenImageIO can write a file of this name's extension.
int erp_oiio_can_write(const char* path);
// Writes `channels` interleaved channels of w x h pixels, float (float_pixels) or 8-bit; 0 on
// success, else 1 with a message in `error`.
int erp_oiio_write(const char* path, int w, int h, int channels, int float_pixels,
                   const void* pixels, char* error, int error_size);
}
