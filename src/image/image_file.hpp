#pragma once

// The one entry point for reading the pictures a scene names (image_map, image_pattern,
// height_field): the file types of POV-Ray 3.7's scene language, found by keyword or by the
// name's extension, each read by its own decoder into 8/16-bit samples (Image) or, for the
// high-dynamic-range types, linear floats (FloatImage).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "image/float_image.hpp"
#include "image/image.hpp"

namespace solidray {

// POV-Ray 3.7's image file keywords. pot is a GIF holding 16-bit values (height fields).
enum class ImageFileType { png, jpeg, gif, tga, ppm, pgm, hdr, exr, tiff, iff, sys, pot };

// The type a scene keyword names (png, jpeg, gif, tga, ppm, pgm, hdr, exr, tiff, iff, sys,
// pot); nullopt for any other word.
std::optional<ImageFileType> image_file_type_from_keyword(std::string_view word);
// The type a file name's extension names, ignoring case: .png, .jpg/.jpeg/.jpe, .gif, .tga,
// .ppm/.pnm, .pgm, .hdr/.pic, .exr, .tif/.tiff, .iff, .pot; nullopt for anything else.
std::optional<ImageFileType> image_file_type_from_extension(const std::filesystem::path& path);
// The keyword of a type ("jpeg").
std::string_view image_file_type_keyword(ImageFileType type);
// The type the file's first bytes show (PNG, JPEG, GIF, Radiance, OpenEXR, TIFF, Netpbm
// signatures); nullopt when they show none of these (TGA has no signature) or the file cannot
// be read. Only for error messages: a file is read as its keyword or extension says.
std::optional<ImageFileType> sniff_image_file_type(const std::filesystem::path& path);

// A picture as read: `image` for the 8/16-bit types; `linear` (channels R, G, B and, where
// the file has it, A) for hdr and exr, whose samples are linear light, above 1 where bright.
struct SourceImage {
  ImageFileType type = ImageFileType::png;
  Image image;
  FloatImage linear;
  bool is_float() const { return !linear.samples.empty(); }
  int width() const { return is_float() ? linear.width : image.width; }
  int height() const { return is_float() ? linear.height : image.height; }
};

// Reads `path` as `type`. With palette_indices a palette image (PNG, GIF, colour-mapped TGA)
// gives its indices (Image::palette set) instead of its colours. pot files are read as the
// GIF they are (the caller joins the two halves). Types without a reader here (tiff, iff,
// sys) and any damage throw std::runtime_error with a message that names the file.
SourceImage read_image_file(const std::filesystem::path& path, ImageFileType type, bool palette_indices = false);

}  // namespace solidray
