#pragma once

// The interface between exr_io.cpp and the OpenEXR module (exr_codec.cpp, built as
// libsolidray_exr.so and loaded with dlopen on first use). Both sides are built by the same
// compiler against the same libstdc++, so the C++ types cross as they are; the entry points
// are extern "C" only so that dlsym finds them by a plain name, and neither throws: a
// failure returns false with OpenEXR's message in *error.

#include <cstdint>
#include <string>
#include <vector>

#include "image/float_image.hpp"

extern "C" {
// Encodes a validated image (ZIP compression, scan lines, 32-bit float channels).
bool solidray_exr_encode(const solidray::FloatImage* image, std::vector<std::uint8_t>* bytes, std::string* error);
// Reads every channel of the file at `path` into an empty *image.
bool solidray_exr_read(const char* path, solidray::FloatImage* image, std::string* error);
}

namespace solidray::detail {

using ExrEncodeFn = decltype(&solidray_exr_encode);
using ExrReadFn = decltype(&solidray_exr_read);

}  // namespace solidray::detail
