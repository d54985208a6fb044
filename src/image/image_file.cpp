// Reading a scene's picture files: the file type from its keyword or extension, and the
// dispatch to the decoders (png_io.cpp, jpeg_codec.cpp, gif_reader.cpp, tga_reader.cpp,
// pnm_reader.cpp, hdr_reader.cpp, exr_io.cpp).

#include "image/image_file.hpp"

#include <array>
#include <cctype>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace solidray {

namespace {

constexpr std::array<std::pair<std::string_view, ImageFileType>, 12> kKeywords = {{
    {"png", ImageFileType::png},
    {"jpeg", ImageFileType::jpeg},
    {"gif", ImageFileType::gif},
    {"tga", ImageFileType::tga},
    {"ppm", ImageFileType::ppm},
    {"pgm", ImageFileType::pgm},
    {"hdr", ImageFileType::hdr},
    {"exr", ImageFileType::exr},
    {"tiff", ImageFileType::tiff},
    {"iff", ImageFileType::iff},
    {"sys", ImageFileType::sys},
    {"pot", ImageFileType::pot},
}};

// An OpenEXR file's channels as a SourceImage's linear RGB(A): R, G and B (a missing one 0),
// or Y alone as grey, and A where present.
FloatImage exr_as_rgba(const FloatImage& file, const std::string& name) {
  int r = -1, g = -1, b = -1, a = -1, y = -1;
  for (std::size_t i = 0; i < file.channels.size(); ++i) {
    const std::string& c = file.channels[i];
    int* slot = c == "R" ? &r : c == "G" ? &g : c == "B" ? &b : c == "A" ? &a : c == "Y" ? &y : nullptr;
    if (slot) *slot = static_cast<int>(i);
  }
  if (r < 0 && g < 0 && b < 0 && y < 0) throw std::runtime_error("cannot read " + name + ": no R, G, B or Y channel");
  std::vector<std::string> names = {"R", "G", "B"};
  if (a >= 0) names.push_back("A");
  FloatImage out(file.width, file.height, names);
  const std::size_t n = file.channels.size();
  for (int yy = 0; yy < file.height; ++yy)
    for (int x = 0; x < file.width; ++x) {
      const float* p = &file.samples[(std::size_t(yy) * file.width + x) * n];
      const std::array<int, 3> source = (r < 0 && g < 0 && b < 0) ? std::array<int, 3>{y, y, y} : std::array<int, 3>{r, g, b};
      for (int c = 0; c < 3; ++c) out.at(x, yy, c) = source[c] >= 0 ? p[source[c]] : 0.0f;
      if (a >= 0) out.at(x, yy, 3) = p[a];
    }
  return out;
}

}  // namespace

std::optional<ImageFileType> image_file_type_from_keyword(std::string_view word) {
  for (const auto& [keyword, type] : kKeywords)
    if (keyword == word) return type;
  return std::nullopt;
}

std::string_view image_file_type_keyword(ImageFileType type) {
  for (const auto& [keyword, t] : kKeywords)
    if (t == type) return keyword;
  return "?";
}

std::optional<ImageFileType> image_file_type_from_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".jpg" || ext == ".jpeg" || ext == ".jpe") return ImageFileType::jpeg;
  if (ext == ".pnm") return ImageFileType::ppm;
  if (ext == ".pic") return ImageFileType::hdr;
  if (ext == ".tif") return ImageFileType::tiff;
  if (ext.size() > 1 && ext != ".sys") return image_file_type_from_keyword(std::string_view(ext).substr(1));
  return std::nullopt;
}

std::optional<ImageFileType> sniff_image_file_type(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  auto starts = [&](const char* magic, std::size_t n) { return got >= n && std::memcmp(head, magic, n) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return ImageFileType::png;
  if (starts("\xff\xd8\xff", 3)) return ImageFileType::jpeg;
  if (starts("GIF8", 4)) return ImageFileType::gif;
  if (starts("#?", 2)) return ImageFileType::hdr;
  if (starts("\x76\x2f\x31\x01", 4)) return ImageFileType::exr;
  if (starts("II*\0", 4) || starts("MM\0*", 4)) return ImageFileType::tiff;
  if (starts("FORM", 4)) return ImageFileType::iff;
  if (got >= 2 && head[0] == 'P' && (head[1] == '3' || head[1] == '6')) return ImageFileType::ppm;
  if (got >= 2 && head[0] == 'P' && (head[1] == '2' || head[1] == '5')) return ImageFileType::pgm;
  return std::nullopt;
}

SourceImage read_image_file(const std::filesystem::path& path, ImageFileType type, bool palette_indices) {
  const std::string name = quoted_file_name(path);
  SourceImage out;
  out.type = type;
  try {
    switch (type) {
      case ImageFileType::png: out.image = read_png(path, palette_indices); break;
      case ImageFileType::jpeg: out.image = read_jpeg(path); break;
      case ImageFileType::gif:
      case ImageFileType::pot: out.image = read_gif(path, palette_indices || type == ImageFileType::pot); break;
      case ImageFileType::tga: out.image = read_tga(path, palette_indices); break;
      case ImageFileType::ppm:
      case ImageFileType::pgm: out.image = read_pnm(path); break;
      case ImageFileType::hdr: out.linear = read_hdr(path); break;
      case ImageFileType::exr: out.linear = exr_as_rgba(read_exr(path), name); break;
      case ImageFileType::tiff: out.image = read_tiff(path, palette_indices); break;
      case ImageFileType::iff:
        throw std::runtime_error("cannot read " + name + ": IFF files are not supported (convert the image to PNG)");
      case ImageFileType::sys:
        throw std::runtime_error("cannot read " + name +
                                 ": 'sys' (the platform's own format) is not supported (name the file's type, e.g. png)");
    }
  } catch (const std::runtime_error& e) {
    // Read as the scene says; when the bytes show another type, say so.
    const auto seen = sniff_image_file_type(path);
    if (seen && *seen != type && !(type == ImageFileType::pot && *seen == ImageFileType::gif) &&
        !(type == ImageFileType::ppm && *seen == ImageFileType::pgm) && !(type == ImageFileType::pgm && *seen == ImageFileType::ppm))
      throw std::runtime_error(std::string(e.what()) + " (its contents look like a " +
                               std::string(image_file_type_keyword(*seen)) + " file)");
    throw;
  }
  return out;
}

}  // namespace solidray
