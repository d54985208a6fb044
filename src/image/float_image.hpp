#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace solidray {

// Linear floating-point samples for high-dynamic-range files (OpenEXR): named channels,
// interleaved per pixel, row 0 at the top. Nothing is clamped or encoded: a value of 2 is
// twice as bright as 1, and +∞ is allowed (the depth of a ray that hits nothing).
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;  // e.g. {"R", "G", "B"} or {"Z"}
  std::vector<float> samples;         // width·height·channels.size()

  FloatImage() = default;
  FloatImage(int w, int h, std::vector<std::string> names)
      : width(w), height(h), channels(std::move(names)), samples(std::size_t(w) * h * channels.size()) {}
  float& at(int x, int y, int channel) { return samples[(std::size_t(y) * width + x) * channels.size() + channel]; }
  float at(int x, int y, int channel) const {
    return samples[(std::size_t(y) * width + x) * channels.size() + channel];
  }
};

// Writes an OpenEXR file of 32-bit float channels (ZIP compression, scan lines), atomically
// like write_image: an existing file is replaced only by a complete one. Throws
// std::runtime_error on failure, std::invalid_argument for a malformed image.
void write_exr(const FloatImage& image, const std::filesystem::path& path);

// Writes a Radiance RGBE (.hdr) file of an R, G, B image, atomically like write_image (the
// channels must be R, G, B; negative values are written as 0). Throws as write_exr does.
void write_hdr(const FloatImage& image, const std::filesystem::path& path);

// Loads the OpenEXR codec module now (exr_io.cpp; write_exr and read_exr otherwise load it
// on first use), so that a program can fail before its work rather than after it. Throws
// std::runtime_error naming the places it looked when the module cannot be loaded.
void load_exr_codec();

// Reads every channel of an OpenEXR file as 32-bit floats, in the file's channel order
// (alphabetical, as OpenEXR stores them). Throws std::runtime_error on failure.
FloatImage read_exr(const std::filesystem::path& path);

}  // namespace solidray
