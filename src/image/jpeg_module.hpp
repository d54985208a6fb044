#pragma once

// The interface between jpeg_io.cpp and the JPEG module (jpeg_codec.cpp, built as
// libsolidray_jpeg.so against libjpeg-turbo and loaded with dlopen on first use; see
// codec_module.hpp). As for the OpenEXR module, both sides are built by the same compiler, so
// the C++ types cross as they are; the entry point does not throw: a failure returns false
// with a message ("cannot read 'file': why") in *error.

#include <string>

#include "image/image.hpp"

extern "C" {
// Decodes the JPEG file at `path` into an empty *image (8-bit RGB, grey expanded).
bool solidray_jpeg_read(const char* path, solidray::Image* image, std::string* error);
}

namespace solidray::detail {

using JpegReadFn = decltype(&solidray_jpeg_read);

}  // namespace solidray::detail
