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
  // The readers: the file's alpha (opacity, 0 clear to max_value() opaque, not premultiplied
  // unless the file says so), one a pixel in the order of the samples; empty when the file has
  // none (an alpha channel, a PNG's tRNS chunk, a GIF's transparent index). The writers of
  // PNG, TGA and BMP write it as a fourth channel (straight alpha: the samples are not
  // premultiplied); PPM and JPEG have none and ignore it.
  std::vector<std::uint16_t> alpha;
  // The readers: the file was greyscale (R = G = B here). The PNG and PPM writers: write one
  // grey channel, the R samples (a grey PNG or PGM file); the other writers ignore it.
  bool grey = false;
  bool palette = false;  // the readers: the file had a palette (expanded to RGB, or its indices)

  std::uint16_t at(int x, int y, int channel) const { return samples[(std::size_t(y) * width + x) * 3 + channel]; }
  std::uint16_t max_value() const { return bits == 16 ? 65535 : 255; }
  bool has_alpha() const { return !alpha.empty(); }
};

// A file's name as the readers' errors give it, in single quotes: "cannot read 'a.png': …".
inline std::string quoted_file_name(const std::filesystem::path& path) {
  std::string name = "'";
  name += path.string();
  name += '\'';
  return name;
}

// The formats solidray writes, with POV-Ray's +F letters: PNG (N) and PPM (P), 8 or 16 bits
// per channel; TGA (T), run-length encoded TGA (C), BMP (B) and JPEG (J), 8 bits — all
// holding encoded colour from an Image; Radiance HDR (H) and OpenEXR (E), linear floats
// written from a FloatImage (write_hdr, write_exr).
enum class ImageFormat { png, ppm, tga, tga_rle, bmp, jpeg, hdr, exr };

// Whether the format holds linear floats (written from a FloatImage), not encoded colour.
constexpr bool holds_floats(ImageFormat format) { return format == ImageFormat::hdr || format == ImageFormat::exr; }
// Whether the format has an alpha channel (POV-Ray's +UA writes one to these).
constexpr bool holds_alpha(ImageFormat format) {
  return format == ImageFormat::png || format == ImageFormat::tga || format == ImageFormat::tga_rle ||
         format == ImageFormat::bmp || format == ImageFormat::exr;
}
// Whether the format holds 16-bit samples as well as 8-bit ones.
constexpr bool holds_16_bits(ImageFormat format) { return format == ImageFormat::png || format == ImageFormat::ppm; }

// The format named by a file extension (.png, .ppm, .tga, .bmp, .jpg/.jpeg, .hdr, .exr; a .tga
// is uncompressed); throws InputError for anything else.
ImageFormat format_from_extension(const std::filesystem::path& path);

// The JPEG quality POV-Ray 3.7 writes when none is given.
constexpr int default_jpeg_quality = 85;

// Writes an image of one of the encoded-colour formats atomically: the bytes go to a
// temporary file in the same folder, which is renamed over `path` only once complete, so an
// existing good image is never replaced by a partial one. Throws std::runtime_error (with the
// reason) on failure, leaving no temporary behind; std::invalid_argument for a float format
// or a bit depth the format does not hold.
void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format,
                 int jpeg_quality = default_jpeg_quality);

// Loads the JPEG codec module now (read_jpeg and JPEG output otherwise load it on first use),
// so that a program can fail before its work rather than after it.
void load_jpeg_codec();

// Checks, before rendering starts, that `path` can be written (its folder exists and is
// writable, and `path` is not a folder). Throws InputError with the reason otherwise.
void check_writable(const std::filesystem::path& path);

// Reads an 8- or 16-bit PNG (grey, grey+alpha, RGB, RGBA, palette → RGB; an alpha channel or
// a tRNS chunk goes to Image::alpha).
// file_gamma is the file's encoding: 0 (sRGB) unless a gAMA chunk without an sRGB chunk gives
// another (a gAMA of 0.4545 gives 2.2).
// Throws std::runtime_error on failure.
// With palette_indices, a file with a palette gives its indices instead (in all three
// channels, 8 bits, `palette` set): what POV-Ray's height fields read.
Image read_png(const std::filesystem::path& path, bool palette_indices = false);

// Reads a Netpbm PGM or PPM file (P2, P3, P5, P6; maxval up to 65535: 8-bit samples up to
// 255, else 16-bit; other maxvals rescaled). grey is set for PGM. Throws std::runtime_error.
Image read_pnm(const std::filesystem::path& path);

// Reads a TGA file (colour-mapped, true-colour or grey; plain or RLE; 8 to 32 bits; the alpha
// of 32-bit pixels and colour maps in Image::alpha) into 8-bit RGB. grey for grey images; with
// palette_indices a colour-mapped one gives its indices (in all three channels, `palette`
// set). Throws std::runtime_error.
Image read_tga(const std::filesystem::path& path, bool palette_indices = false);

// Reads a baseline or progressive JPEG (libjpeg-turbo) into 8-bit RGB: grey files (grey set),
// YCbCr and Adobe's CMYK/YCCK (converted as Adobe writes them, inverted). file_gamma 0: the
// samples are taken as sRGB, as POV-Ray 3.7 takes them. Throws std::runtime_error.
Image read_jpeg(const std::filesystem::path& path);

// Reads the first image of a GIF (87a or 89a; interlaced or not; its local colour table or
// the global one) into 8-bit RGB, `palette` set; the 89a transparent index gives that entry
// alpha 0. The frame's own size is the image's (its offset on the logical screen is
// ignored). With palette_indices, the indices in all three channels. Throws
// std::runtime_error for a damaged or truncated file.
Image read_gif(const std::filesystem::path& path, bool palette_indices = false);

// Reads the first image of a baseline TIFF file (strips; uncompressed, PackBits or LZW,
// Predictor 1 or 2; 8 or 16 bits; grey, RGB or 8-bit palette, with or without alpha) into
// 8-bit RGB (16-bit with alpha), file_gamma 1 (linear, as POV-Ray takes TIFF). With
// palette_indices a palette image gives its indices (in all three channels, 8 bits,
// `palette` set, alpha dropped): what POV-Ray's height fields read. Throws
// std::runtime_error for what it does not read (tiles, other compressions) and for a
// damaged or truncated file.
Image read_tiff(const std::filesystem::path& path, bool palette_indices = false);
struct FloatImage;
// Reads a Radiance RGBE picture (.hdr, .pic: flat, run-length encoded and old-style RLE
// scanlines; -Y H +X W, +Y H +X W orientation) as linear floats, channels R, G, B. Throws
// std::runtime_error.
FloatImage read_hdr(const std::filesystem::path& path);

}  // namespace solidray
