#pragma once

// The interface between jpeg_io.cpp and the JPEG module (jpeg_codec.cpp, built as
// libsolidray_jpeg.so against libjpeg-turbo and loaded with dlopen on first use; see
// codec_module.hpp). As for the OpenEXR module, both sides are built by the same compiler, so
// the C++ types cross as they are; the entry point does not throw: a failure returns false
// with a message ("cannot read 'file': why") in *error.

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"

extern "C" {
// Decodes the JPEG file at `path` into an empty *image (8-bit RGB, grey expanded).
bool solidray_jpeg_read(const char* path, solidray::Image* image, std::string* error);
// Encodes a validated 8-bit RGB image at `quality` (1–100) without chroma subsampling (as
// POV-Ray 3.7 writes JPEG) into *bytes.
bool solidray_jpeg_encode(const solidray::Image* image, int quality, std::vector<std::uint8_t>* bytes,
                          std::string* error);
}

namespace solidray::detail {

using JpegReadFn = decltype(&solidray_jpeg_read);
using JpegEncodeFn = decltype(&solidray_jpeg_encode);

}  // namespace solidray::detail
