// JPEG decoding with libjpeg-turbo's classic API, built as a module of its own
// (libsolidray_jpeg.so) that jpeg_io.cpp loads with dlopen the first time a JPEG file is read,
// so that libjpeg is not mapped and relocated at every start of the program. No exception
// leaves the module: solidray_jpeg_read reports a failure as a message and returns false.
//
// libjpeg reports errors through error_exit, which must not return: it longjmps back to the
// function that called setjmp. As in png_io.cpp, every function that calls setjmp holds only
// trivial locals and calls nothing but libjpeg, so the jump skips no destructor.

// jpeglib.h needs size_t and FILE declared before it.
#include <csetjmp>
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/jpeg_module.hpp"

namespace solidray {
namespace {

struct JpegErrors {
  jpeg_error_mgr manager;  // first: libjpeg's cinfo->err points here
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

[[noreturn]] void on_jpeg_error(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

// Warnings (corrupt data that libjpeg can step over, extraneous bytes) leave a usable image.
void on_jpeg_warning(j_common_ptr, int) {}

// Refuse absurd sizes before allocating (a corrupt header must not ask for terabytes).
constexpr unsigned kMaxSide = 65500;
constexpr unsigned long kMaxPixels = 1ul << 28;

struct JpegLayout {
  unsigned width = 0, height = 0;
  int components = 0;        // after conversion: 1 (grey), 3 (RGB) or 4 (CMYK)
  bool adobe_inverted = false;  // CMYK written by Adobe: every channel inverted
};

bool read_jpeg_header(jpeg_decompress_struct* info, JpegErrors* errors, const unsigned char* data, unsigned long size,
                      JpegLayout* layout) {
  if (setjmp(errors->jump)) return false;
  jpeg_mem_src(info, data, size);
  jpeg_read_header(info, TRUE);
  // Grey stays grey, YCbCr becomes RGB, CMYK and YCCK become CMYK (converted by the caller).
  if (info->jpeg_color_space == JCS_CMYK || info->jpeg_color_space == JCS_YCCK) {
    info->out_color_space = JCS_CMYK;
  } else if (info->jpeg_color_space != JCS_GRAYSCALE) {
    info->out_color_space = JCS_RGB;
  }
  layout->adobe_inverted = info->saw_Adobe_marker;
  layout->width = info->image_width;
  layout->height = info->image_height;
  if (layout->width == 0 || layout->height == 0 || layout->width > kMaxSide || layout->height > kMaxSide ||
      static_cast<unsigned long>(layout->width) * layout->height > kMaxPixels) {
    std::snprintf(errors->message, sizeof errors->message, "unsupported size %u x %u", layout->width, layout->height);
    return false;
  }
  jpeg_start_decompress(info);
  layout->components = info->output_components;
  return true;
}

bool read_jpeg_rows(jpeg_decompress_struct* info, JpegErrors* errors, unsigned char* pixels, std::size_t row_bytes) {
  if (setjmp(errors->jump)) return false;
  while (info->output_scanline < info->output_height) {
    JSAMPROW row = pixels + info->output_scanline * row_bytes;
    jpeg_read_scanlines(info, &row, 1);
  }
  // jpeg_finish_decompress is left out on purpose: damage after the last scanline does not
  // make the image unusable.
  return true;
}

struct JpegGuard {
  jpeg_decompress_struct info{};
  ~JpegGuard() { jpeg_destroy_decompress(&info); }
};

Image decode_jpeg_file(const std::filesystem::path& path) {
  const std::string name = quoted_file_name(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < 3 || data[0] != 0xff || data[1] != 0xd8)
    throw std::runtime_error("cannot read " + name + ": not a JPEG file");

  JpegErrors errors;
  JpegGuard guard;
  guard.info.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = on_jpeg_error;
  errors.manager.emit_message = on_jpeg_warning;
  jpeg_create_decompress(&guard.info);

  JpegLayout layout;
  if (!read_jpeg_header(&guard.info, &errors, data.data(), static_cast<unsigned long>(data.size()), &layout))
    throw std::runtime_error("cannot read " + name + ": " + errors.message);
  if (layout.components != 1 && layout.components != 3 && layout.components != 4)
    throw std::runtime_error("cannot read " + name + ": unsupported JPEG layout (" + std::to_string(layout.components) +
                             " components)");
  const std::size_t row_bytes = std::size_t(layout.width) * layout.components;
  std::vector<unsigned char> pixels;
  try {
    pixels.resize(row_bytes * layout.height);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("cannot read " + name + ": image too large for memory");
  }
  if (!read_jpeg_rows(&guard.info, &errors, pixels.data(), row_bytes))
    throw std::runtime_error("cannot read " + name + ": " + errors.message);

  Image image;
  image.width = static_cast<int>(layout.width);
  image.height = static_cast<int>(layout.height);
  image.bits = 8;
  image.file_gamma = 0;  // sRGB (measured: POV-Ray gives back the bytes of a JPEG it wrote)
  image.grey = layout.components == 1;
  const std::size_t count = std::size_t(layout.width) * layout.height;
  image.samples.resize(count * 3);
  for (std::size_t p = 0; p < count; ++p) {
    const unsigned char* in_pixel = pixels.data() + p * layout.components;
    std::uint16_t* out = &image.samples[3 * p];
    if (layout.components == 1) {
      out[0] = out[1] = out[2] = in_pixel[0];
    } else if (layout.components == 3) {
      for (int c = 0; c < 3; ++c) out[c] = in_pixel[c];
    } else {
      // CMYK: red = (1 − c)(1 − k) and so on; Adobe stores every channel inverted, so the
      // bytes are already 255·(1 − c) and 255·(1 − k).
      auto keep = [&](int c) { return layout.adobe_inverted ? in_pixel[c] : 255 - in_pixel[c]; };
      const int k = keep(3);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint16_t>((keep(c) * k + 127) / 255);
    }
  }
  return image;
}

// Compression: every error longjmps back here (trivial locals only, as above).
bool compress_rows(jpeg_compress_struct* info, JpegErrors* errors, const solidray::Image& image, int quality,
                   unsigned char** buffer, unsigned long* size, unsigned char* row) {
  if (setjmp(errors->jump)) return false;
  jpeg_mem_dest(info, buffer, size);
  info->image_width = static_cast<JDIMENSION>(image.width);
  info->image_height = static_cast<JDIMENSION>(image.height);
  info->input_components = 3;
  info->in_color_space = JCS_RGB;
  jpeg_set_defaults(info);
  jpeg_set_quality(info, quality, TRUE);
  for (int c = 0; c < info->num_components; ++c) {  // no chroma subsampling (4:4:4)
    info->comp_info[c].h_samp_factor = 1;
    info->comp_info[c].v_samp_factor = 1;
  }
  jpeg_start_compress(info, TRUE);
  while (info->next_scanline < info->image_height) {
    const std::size_t start = std::size_t(info->next_scanline) * image.width * 3;
    for (std::size_t i = 0; i < std::size_t(image.width) * 3; ++i) row[i] = static_cast<unsigned char>(image.samples[start + i]);
    JSAMPROW rows[1] = {row};
    jpeg_write_scanlines(info, rows, 1);
  }
  jpeg_finish_compress(info);
  return true;
}

struct CompressGuard {
  jpeg_compress_struct info{};
  unsigned char* buffer = nullptr;
  ~CompressGuard() {
    jpeg_destroy_compress(&info);
    std::free(buffer);
  }
};

}  // namespace
}  // namespace solidray

bool solidray_jpeg_encode(const solidray::Image* image, int quality, std::vector<std::uint8_t>* bytes,
                          std::string* error) {
  try {
    if (image->bits != 8) throw std::invalid_argument("JPEG files hold 8 bits per channel");
    solidray::JpegErrors errors;
    solidray::CompressGuard guard;
    guard.info.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = solidray::on_jpeg_error;
    errors.manager.emit_message = solidray::on_jpeg_warning;
    jpeg_create_compress(&guard.info);
    std::vector<unsigned char> row(std::size_t(image->width) * 3);
    unsigned long size = 0;
    if (!solidray::compress_rows(&guard.info, &errors, *image, quality, &guard.buffer, &size, row.data()))
      throw std::runtime_error(errors.message);
    bytes->assign(guard.buffer, guard.buffer + size);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

bool solidray_jpeg_read(const char* path, solidray::Image* image, std::string* error) {
  try {
    *image = solidray::decode_jpeg_file(path);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}
