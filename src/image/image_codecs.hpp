#pragma once

// Encoders used by write_image (private to src/image). Each turns a validated Image into the
// complete bytes of a file, so that all file-system handling (temporary file, flush, rename,
// clean-up) lives in one place, image_writer.cpp.

#include <cstdint>
#include <vector>

#include <filesystem>

#include "image/float_image.hpp"
#include "image/image.hpp"

namespace solidray::detail {

// Throws std::invalid_argument when `image` is not a well-formed 8- or 16-bit RGB image
// (size, sample count, samples above max_value()): a programming error, not an I/O one.
void validate_image(const Image& image);

std::vector<std::uint8_t> encode_png(const Image& image);
std::vector<std::uint8_t> encode_ppm(const Image& image);
std::vector<std::uint8_t> encode_exr(const FloatImage& image);

// The one place files are written: `bytes` go to a temporary file beside `path`, flushed,
// then renamed over it. Throws std::runtime_error (with the reason), leaving no temporary.
void write_file_atomically(const std::vector<std::uint8_t>& bytes, const std::filesystem::path& path);

}  // namespace solidray::detail
