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

// The pieces of encode_png that the band encoder (png_stream.hpp) puts together.
struct PngHeader {
  int width = 0;
  int height = 0;
  int bits = 8;
  double file_gamma = 0.0;  // 0: sRGB chunks; else a gAMA of 1/file_gamma
  bool alpha = false;       // colour type RGBA (6), else RGB (2)
  bool grey = false;        // grey (0) or grey with alpha (4) instead
};
// `rows` rows of `width` RGB samples of `bits` (8 or 16) → PNG scanlines, each the SUB
// filter byte then the row filtered with SUB: (width·3·bytes + 1) bytes per row.
void filter_png_rows(const std::uint16_t* in, int width, int bits, std::size_t rows, std::uint8_t* out);
// The IDAT stream (one zlib stream) of an image with alpha or a grey one, which the band
// encoder (three samples a pixel) does not take: its scanlines SUB-filtered with the
// image's channels — grey or RGB, then alpha if it has some — deflated by zlib (png_io.cpp).
std::vector<std::uint8_t> unbanded_png_idat(const Image& image);
// Signature, IHDR, colour chunks, text, `idat` (one zlib stream) as IDAT chunks, IEND.
std::vector<std::uint8_t> assemble_png(const PngHeader& header, const std::vector<std::uint8_t>& idat);
std::vector<std::uint8_t> encode_ppm(const Image& image);
// 8-bit images only (std::invalid_argument otherwise): TGA plain or run-length encoded
// (tga_writer.cpp), BMP (bmp_writer.cpp), JPEG at quality 1–100 (jpeg_io.cpp, the module).
// TGA and BMP write Image::alpha, when there is one, as a fourth byte a pixel (32 bits);
// PPM and JPEG have no alpha and ignore it.
std::vector<std::uint8_t> encode_tga(const Image& image, bool run_length);
std::vector<std::uint8_t> encode_bmp(const Image& image);
std::vector<std::uint8_t> encode_jpeg(const Image& image, int quality);
std::vector<std::uint8_t> encode_exr(const FloatImage& image);
// Radiance RGBE of an R, G, B float image (hdr_writer.cpp).
std::vector<std::uint8_t> encode_hdr(const FloatImage& image);

// The one place files are written: `bytes` go to a temporary file beside `path`, flushed,
// then renamed over it. Throws std::runtime_error (with the reason), leaving no temporary.
void write_file_atomically(const std::vector<std::uint8_t>& bytes, const std::filesystem::path& path);

}  // namespace solidray::detail
