// PNG encoding and decoding with libpng's classic API.
//
// libpng reports errors by longjmp. setjmp/longjmp is only defined behaviour in C++ when the
// jump skips no non-trivial destructor, so every function below that calls setjmp holds only
// trivial locals and does nothing but call libpng; buffers, guards and exceptions live in the
// callers, which never see a longjmp.

#include <fmt/format.h>
#include <png.h>
#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

#include "image/image.hpp"
#include "image/image_codecs.hpp"
#include "image/png_stream.hpp"

namespace solidray {
namespace {

using detail::PngHeader;

// What the error and write callbacks record for the C++ side.
struct PngContext {
  char message[256] = "";
  std::vector<std::uint8_t>* output = nullptr;
  bool out_of_memory = false;
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(context->message, sizeof context->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

// Warnings (unknown chunks, odd ICC profiles) do not affect the samples: ignore them.
void on_png_warning(png_structp, png_const_charp) {}

void append_png_bytes(png_structp png, png_bytep data, std::size_t length) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  try {
    context->output->insert(context->output->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    context->out_of_memory = true;
  }
  // png_error longjmps, so it must not be called from inside the catch handler.
  if (context->out_of_memory) png_error(png, "out of memory");
}

void flush_png_bytes(png_structp) {}

struct PngWriteGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriteGuard() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

struct PngReadGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::FILE* file = nullptr;
  ~PngReadGuard() {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

// Colour metadata: the samples are sRGB-encoded (POV-Ray 3.7's default File_Gamma, and what
// the film step produces), so the file carries an sRGB chunk, plus the gAMA (1/2.2 as
// 45455) and cHRM chunks that the PNG specification recommends beside it for decoders that do
// not know sRGB. POV-Ray 3.7 writes sRGB and gAMA the same way. The chunks only label the
// data; the samples themselves are written unchanged. Samples encoded for a power-law
// File_Gamma g (Image::file_gamma) carry only a gAMA chunk of 1/g.
bool write_png_stream(png_structp png, png_infop info, const PngHeader& image, const std::uint8_t* idat,
                      std::size_t idat_size) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, nullptr, append_png_bytes, flush_png_bytes);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), image.bits,
               image.grey ? (image.alpha ? PNG_COLOR_TYPE_GRAY_ALPHA : PNG_COLOR_TYPE_GRAY)
                          : (image.alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB),
               PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (image.file_gamma > 0)
    png_set_gAMA(png, info, 1.0 / image.file_gamma);  // a power-law file gamma: gAMA alone
  else
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  static char software_key[] = "Software";
  static char software_text[] = "solidray";
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = software_key;
  text.text = software_text;
  png_set_text(png, info, &text, 1);
  png_write_info(png, info);
  // The image data comes compressed already (see encode_png): IDAT chunks of at most 1 MiB,
  // then IEND, as libpng's own writer would end the file.
  constexpr std::size_t kIdatChunk = std::size_t(1) << 20;
  for (std::size_t done = 0; done < idat_size; done += kIdatChunk)
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), idat + done, std::min(kIdatChunk, idat_size - done));
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  return true;
}

struct PngLayout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int channels = 0;
  std::size_t row_bytes = 0;
  double file_gamma = 0.0;  // as Image::file_gamma: 0 sRGB (also when the file says nothing)
  bool alpha = false;    // a fourth channel: the file's alpha (or its tRNS chunk as alpha)
  bool grey = false;     // the file's colour type
  bool palette = false;
  bool palette_kept = false;  // the indices are read, not the colours
};

// Reads the header and sets up the conversions to 8- or 16-bit RGB: palette → RGB, grey of
// 1/2/4 bits → 8 bits, grey → RGB, alpha (a channel or a tRNS chunk) kept as a fourth channel.
// No gamma transform: the samples arrive exactly as stored.
bool read_png_header(png_structp png, png_infop info, std::FILE* file, PngLayout* layout, bool palette_indices) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  // Refuse absurd sizes before allocating (a corrupt header must not ask for terabytes).
  png_set_user_limits(png, 100000, 100000);
  png_read_info(png, info);
  // The encoding: an sRGB chunk wins; else a gAMA chunk's value g (the file stores
  // sample = linear^g, so the encoding exponent is 1/g); else sRGB, as POV-Ray 3.7 assumes.
  double file_gamma = 0;
  if (!png_get_valid(png, info, PNG_INFO_sRGB) && png_get_gAMA(png, info, &file_gamma) && file_gamma > 0)
    layout->file_gamma = 1 / file_gamma;
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  layout->grey = color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA;
  layout->palette = color_type == PNG_COLOR_TYPE_PALETTE;
  layout->palette_kept = layout->palette && palette_indices;
  if (color_type == PNG_COLOR_TYPE_PALETTE && palette_indices) {
    png_set_packing(png);  // 1, 2 and 4-bit indices to one byte each
  } else if (color_type == PNG_COLOR_TYPE_PALETTE) {
    png_set_palette_to_rgb(png);
  }
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (((color_type & PNG_COLOR_MASK_ALPHA) || png_get_valid(png, info, PNG_INFO_tRNS)) && !layout->palette_kept) {
    // A tRNS chunk (a palette's per-entry alpha, or one transparent grey or colour) becomes a
    // full alpha channel, as an alpha channel is.
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    layout->alpha = true;
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout->width = png_get_image_width(png, info);
  layout->height = png_get_image_height(png, info);
  layout->bit_depth = png_get_bit_depth(png, info);
  layout->channels = png_get_channels(png, info);
  layout->row_bytes = png_get_rowbytes(png, info);
  return true;
}

bool read_png_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  // png_read_end is left out on purpose: once the pixels are in, damage in trailing chunks
  // (or a missing IEND) does not make the image unusable.
  png_read_image(png, rows);
  return true;
}

}  // namespace

namespace detail {

void filter_png_rows(const std::uint16_t* in, int width, int bits, std::size_t rows, std::uint8_t* out) {
  const std::size_t bytes_per_sample = bits == 16 ? 2 : 1;
  const std::size_t samples_per_row = std::size_t(width) * 3;
  const std::size_t row_bytes = samples_per_row * bytes_per_sample, pixel_bytes = 3 * bytes_per_sample;
  const std::size_t line_bytes = row_bytes + 1;
  for (std::size_t y = 0; y < rows; ++y, in += samples_per_row, out += line_bytes) {
    out[0] = PNG_FILTER_VALUE_SUB;
    std::uint8_t* row = out + 1;
    // The row's bytes (16-bit samples most significant byte first, as PNG stores them),
    // then SUB in place from the right, so each byte's left neighbour is still unfiltered.
    if (bytes_per_sample == 2) {
      for (std::size_t i = 0; i < samples_per_row; ++i) {
        row[2 * i] = std::uint8_t(in[i] >> 8);
        row[2 * i + 1] = std::uint8_t(in[i] & 0xff);
      }
    } else {
      for (std::size_t i = 0; i < samples_per_row; ++i) row[i] = std::uint8_t(in[i]);
    }
    for (std::size_t x = row_bytes; x-- > pixel_bytes;) row[x] = std::uint8_t(row[x] - row[x - pixel_bytes]);
  }
}

std::vector<std::uint8_t> assemble_png(const PngHeader& header, const std::vector<std::uint8_t>& idat) {
  std::vector<std::uint8_t> output;
  output.reserve(idat.size() + 1024);
  PngContext context;
  context.output = &output;
  PngWriteGuard guard;
  guard.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, on_png_error, on_png_warning);
  if (!guard.png) throw std::runtime_error("cannot create a PNG encoder (out of memory)");
  guard.info = png_create_info_struct(guard.png);
  if (!guard.info) throw std::runtime_error("cannot create a PNG encoder (out of memory)");
  // png_set_write_fn reads the io pointer from the error pointer above (see append_png_bytes).
  if (!write_png_stream(guard.png, guard.info, header, idat.data(), idat.size()))
    throw std::runtime_error(std::string("PNG encoding failed: ") + context.message);
  return output;
}

// The whole image at once goes through the same band encoder as a render's rows do (so the
// two give the same bytes), its bands on all threads.
std::vector<std::uint8_t> unbanded_png_idat(const Image& image) {
  const std::size_t bytes_per_sample = image.bits == 16 ? 2 : 1;
  const int colours = image.grey ? 1 : 3, channels = colours + (image.has_alpha() ? 1 : 0);
  const std::size_t pixel_bytes = std::size_t(channels) * bytes_per_sample;
  const std::size_t row_bytes = std::size_t(image.width) * pixel_bytes, line_bytes = row_bytes + 1;
  std::vector<std::uint8_t> lines(line_bytes * std::size_t(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* out = lines.data() + std::size_t(y) * line_bytes;
    out[0] = PNG_FILTER_VALUE_SUB;
    std::uint8_t* row = out + 1;
    for (int x = 0; x < image.width; ++x) {
      const std::size_t p = std::size_t(y) * image.width + x;
      std::uint16_t samples[4] = {image.samples[3 * p], image.samples[3 * p + 1], image.samples[3 * p + 2], 0};
      if (image.has_alpha()) samples[colours] = image.alpha[p];  // after R, or after R G B
      for (int k = 0; k < channels; ++k) {
        std::uint8_t* at = row + std::size_t(x) * pixel_bytes + std::size_t(k) * bytes_per_sample;
        if (bytes_per_sample == 2) {
          at[0] = std::uint8_t(samples[k] >> 8);  // most significant byte first
          at[1] = std::uint8_t(samples[k] & 0xff);
        } else {
          at[0] = std::uint8_t(samples[k]);
        }
      }
    }
    // SUB from the right, so each byte's left neighbour is still unfiltered.
    for (std::size_t i = row_bytes; i-- > pixel_bytes;) row[i] = std::uint8_t(row[i] - row[i - pixel_bytes]);
  }
  uLongf size = compressBound(uLong(lines.size()));
  std::vector<std::uint8_t> idat(size);
  if (compress2(idat.data(), &size, lines.data(), uLong(lines.size()), 6) != Z_OK)
    throw std::runtime_error("PNG encoding failed: zlib could not compress the image");
  idat.resize(size);
  return idat;
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  validate_image(image);
  // With alpha, or grey: a plain zlib stream of their scanlines (such a render is not
  // streamed, and the band encoder is tuned for three samples a pixel).
  if (image.has_alpha() || image.grey)
    return assemble_png(PngHeader{image.width, image.height, image.bits, image.file_gamma, image.has_alpha(), image.grey},
                        unbanded_png_idat(image));
  PngStreamEncoder encoder(image.width, image.height, image.bits, image.file_gamma);
  const int band_rows = encoder.band_rows();
  const int bands = (image.height + band_rows - 1) / band_rows;
  tbb::parallel_for(0, bands, [&](int i) {
    const int y0 = i * band_rows, y1 = std::min(y0 + band_rows, image.height);
    encoder.add_rows(y0, y1, image.samples.data() + std::size_t(y0) * std::size_t(image.width) * 3);
  });
  return encoder.finish();
}

}  // namespace detail

Image read_png(const std::filesystem::path& path, bool palette_indices) {
  const std::string name = fmt::format("'{}'", path.string());
  PngReadGuard guard;
  guard.file = std::fopen(path.c_str(), "rb");
  if (!guard.file) throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));

  png_byte signature[8];
  const std::size_t got = std::fread(signature, 1, sizeof signature, guard.file);
  if (got != sizeof signature) {
    if (std::ferror(guard.file)) throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));
    throw std::runtime_error("cannot read " + name + ": not a PNG file (too short)");
  }
  if (png_sig_cmp(signature, 0, sizeof signature) != 0)
    throw std::runtime_error("cannot read " + name + ": not a PNG file");

  PngContext context;
  guard.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, on_png_error, on_png_warning);
  if (!guard.png) throw std::runtime_error("cannot read " + name + ": out of memory");
  guard.info = png_create_info_struct(guard.png);
  if (!guard.info) throw std::runtime_error("cannot read " + name + ": out of memory");

  PngLayout layout;
  if (!read_png_header(guard.png, guard.info, guard.file, &layout, palette_indices))
    throw std::runtime_error("cannot read " + name + ": " + context.message);
  if (layout.channels != (layout.palette_kept ? 1 : layout.alpha ? 4 : 3) || (layout.bit_depth != 8 && layout.bit_depth != 16))
    throw std::runtime_error("cannot read " + name + ": unsupported PNG layout (" + std::to_string(layout.channels) +
                             " channels of " + std::to_string(layout.bit_depth) + " bits after conversion)");

  std::vector<png_byte> pixels;
  std::vector<png_bytep> rows;
  try {
    pixels.resize(layout.row_bytes * layout.height);
    rows.resize(layout.height);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("cannot read " + name + ": image too large for memory");
  }
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * layout.row_bytes;
  if (!read_png_rows(guard.png, rows.data())) throw std::runtime_error("cannot read " + name + ": " + context.message);

  Image image;
  image.width = int(layout.width);
  image.height = int(layout.height);
  image.bits = layout.bit_depth;
  image.file_gamma = layout.file_gamma;
  image.grey = layout.grey;
  image.palette = layout.palette;
  image.samples.resize(std::size_t(layout.width) * layout.height * 3);
  if (layout.palette_kept) {
    // The index in all three channels.
    for (std::size_t i = 0; i < image.samples.size(); ++i) image.samples[i] = pixels[i / 3];
  } else {
    // RGB or RGBA pixels, 16-bit samples most significant byte first.
    const std::size_t channels = layout.alpha ? 4 : 3, pixel_count = image.samples.size() / 3;
    auto sample = [&](std::size_t k) -> std::uint16_t {
      return image.bits == 16 ? std::uint16_t(pixels[2 * k] << 8 | pixels[2 * k + 1]) : pixels[k];
    };
    if (layout.alpha) image.alpha.resize(pixel_count);
    for (std::size_t p = 0; p < pixel_count; ++p) {
      for (std::size_t c = 0; c < 3; ++c) image.samples[3 * p + c] = sample(channels * p + c);
      if (layout.alpha) image.alpha[p] = sample(channels * p + 3);
    }
  }
  return image;
}

}  // namespace solidray
