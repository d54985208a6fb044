#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace solidray {

// An encoded image ready for a file: 8- or 16-bit RGB samples, row 0 at the top.
// Values are already gamma-encoded; this layer never changes them.
struct Image {
  int width = 0;
  int height = 0;
  int bits = 8;                        // 8 or 16
  double file_gamma = 0.0;             // the encoding the samples carry: 0 sRGB, else power-law γ
  std::vector<std::uint16_t> samples;  // width·height·3, interleaved RGB, row-major
  bool alpha_dropped = false;          // read_png: the file had alpha (or tRNS), not kept
  bool grey = false;                   // read_png: the file was greyscale (R = G = B here)
  bool palette = false;                // read_png: the file had a palette (expanded to RGB, or its indices)

  std::uint16_t at(int x, int y, int channel) const { return samples[(std::size_t(y) * width + x) * 3 + channel]; }
  std::uint16_t max_value() const { return bits == 16 ? 65535 : 255; }
};

enum class ImageFormat { png, ppm, exr };

// The format named by a file extension (.png, .ppm, .exr); throws InputError for anything else.
ImageFormat format_from_extension(const std::filesystem::path& path);

// Writes a PNG or PPM (exr: see float_image.hpp's write_exr) atomically: the bytes go to a temporary file in the same folder, which is renamed
// over `path` only once complete, so an existing good image is never replaced by a partial
// one. Throws std::runtime_error (with the reason) on failure, leaving no temporary behind.
void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format);

// Checks, before rendering starts, that `path` can be written (its folder exists and is
// writable, and `path` is not a folder). Throws InputError with the reason otherwise.
void check_writable(const std::filesystem::path& path);

// Reads an 8- or 16-bit PNG (grey, grey+alpha, RGB, RGBA, palette → RGB; alpha dropped).
// file_gamma is the file's encoding: 0 (sRGB) unless a gAMA chunk without an sRGB chunk gives
// another (a gAMA of 0.4545 gives 2.2).
// Throws std::runtime_error on failure.
// With palette_indices, a file with a palette gives its indices instead (in all three
// channels, 8 bits, `palette` set): what POV-Ray's height fields read.
Image read_png(const std::filesystem::path& path, bool palette_indices = false);

// Reads a Netpbm PGM or PPM file (P2, P3, P5, P6; maxval up to 65535: 8-bit samples up to
// 255, else 16-bit; other maxvals rescaled). grey is set for PGM. Throws std::runtime_error.
Image read_pnm(const std::filesystem::path& path);

// Reads a TGA file (colour-mapped, true-colour or grey; plain or RLE; 8 to 32 bits; alpha
// dropped) into 8-bit RGB. grey for grey images; with palette_indices a colour-mapped one
// gives its indices (in all three channels, `palette` set). Throws std::runtime_error.
Image read_tga(const std::filesystem::path& path, bool palette_indices = false);

}  // namespace solidray
