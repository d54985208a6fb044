// height_field { [png | pgm | ppm | tga] "file" [gamma G] [premultiplied B] | function W, H { f }
//                [smooth] [water_level F] [hierarchy [B]] modifiers }: the image's samples (or
// the function's values) as heights
// (geometry/height_field.hpp). Heights follow POV-Ray 3.7 to the bit, fitted with its trace():
//   8-bit grey PNG   257 · trunc(255 · g), g the grey value as POV-Ray computes it in single
//                    precision (0.297 r + 0.589 g + 0.114 b of v/255): for about a third of
//                    the values this is one step (1/255) below v/255;
//   8-bit PGM, TGA   257 · v (exactly: POV-Ray's readers of these take another path);
//   16-bit grey      the value itself (PNG and PGM);
//   8-bit colour     (PNG, PPM, TGA) 256 · red + green (red the high byte, green the low one: POV-Ray's
//                    convention for 16-bit heights in TGA, PPM and colour PNG files);
//   16-bit colour    (PNG and PPM) trunc(65535 · g), g the single-precision grey of the colour;
// each out of 65536 (geometry/height_field.hpp). The file is found like an image_map's.

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <optional>

#include "image/image.hpp"
#include "image/image_file.hpp"
#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

// POV-Ray's greyscale of a colour, in single precision as it computes it (each product and
// sum rounded to float: the rounding is what makes grey 110 come out as 109.99…).
float povray_grey(float r, float g, float b) {
  const float a = 0.297f * r, c = 0.589f * g, e = 0.114f * b;
  const float s = a + c;
  return s + e;
}

std::uint16_t height_sample(const Image& image, int x, int y, bool png) {
  const std::uint16_t r = image.at(x, y, 0), g = image.at(x, y, 1), b = image.at(x, y, 2);
  if (image.palette) return static_cast<std::uint16_t>(256 * r);  // the index (of any bit depth)
  if (image.bits == 8) {
    if (image.grey && !png) return static_cast<std::uint16_t>(257 * r);  // PGM: exactly v/255
    if (image.grey) {
      const float v = static_cast<float>(r) / 255.0f;
      return static_cast<std::uint16_t>(257 * static_cast<int>(static_cast<double>(povray_grey(v, v, v)) * 255));
    }
    return static_cast<std::uint16_t>(256 * r + g);
  }
  if (image.grey) return r;
  const float grey = povray_grey(r / 65535.0f, g / 65535.0f, b / 65535.0f);
  return static_cast<std::uint16_t>(std::clamp(static_cast<double>(grey) * 65535, 0.0, 65535.0));
}

// A POT file (POV-Ray's 16-bit GIF: twice the field's width, the left half the high bytes of
// the heights, the right half the low bytes, both as palette indices) joined into the field's
// 16-bit samples, row 0 at the top as in the file.
std::vector<std::uint16_t> pot_samples(const Image& indices, int& width) {
  width = indices.width / 2;
  std::vector<std::uint16_t> out(static_cast<std::size_t>(width) * indices.height);
  for (int y = 0; y < indices.height; ++y)
    for (int x = 0; x < width; ++x)
      out[static_cast<std::size_t>(y) * width + x] =
          static_cast<std::uint16_t>(indices.at(x, y, 0) << 8 | indices.at(x + width, y, 0));
  return out;
}

}  // namespace

HeightFieldDesc Parser::parse_height_field_parameters(TokenRef keyword) {
  // The function form: function W, H { f } gives a W × H field with sample (i, j) =
  // f(i/(W−1), (H−1−j)/(H−1), 0) · 65535, truncated and wrapped to 16 bits as POV-Ray does
  // (y runs down the field's rows like an image's, so y = 0 lies at z = 1; a value of −0.5
  // wraps round to half height: fitted to POV-Ray's trace()).
  std::vector<std::uint16_t> samples;
  int width = 0, depth = 0;
  Where at = peek().where();
  std::filesystem::path path;
  ImageFileType file_type = ImageFileType::png;
  if (peek()->is_word("function")) {
    next();  // function
    const Where size_at = peek().where();
    const double w = parse_float("the height_field function's resolution in x");
    accept(",");
    const double h = parse_float("the height_field function's resolution in y");
    if (!(w >= 2 && h >= 2 && w <= 16384 && h <= 16384 && w == std::floor(w) && h == std::floor(h)))
      error(size_at, "a height_field function's resolution must be two whole numbers from 2 to 16384");
    width = static_cast<int>(w);
    depth = static_cast<int>(h);
    // The body: a float function of x, y, z, or a pigment, whose grey (POV-Ray's weights)
    // is the value.
    expect("{", "'function'");
    std::shared_ptr<const FunctionProgram> program;
    std::optional<Pigment> pigment;
    if (accept_word("pigment")) {
      pigment = default_texture().pigment;
      parse_pigment_body(*pigment);
      expect("}", "the height_field's function");
    } else {
      const Where body = peek().where();
      try {
        program = compile_function_body({"x", "y", "z"}, body);
      } catch (const NotCompiled&) {
        skip_to_block_end("function");  // the rest of the body: the caller skips the object
        next();
        throw;
      }
      expect("}", "the height_field's function");
    }
    samples.resize(static_cast<std::size_t>(width) * depth);
    for (int j = 0; j < depth; ++j)
      for (int i = 0; i < width; ++i) {
        const Vec3 p(static_cast<double>(i) / (width - 1), static_cast<double>(depth - 1 - j) / (depth - 1), 0.0);
        double v;
        if (pigment) {
          const Color c = pigment->at(p).rgb;
          v = povray_grey(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b));
        } else {
          v = (*program)(p.x, p.y, p.z);
        }
        const double scaled = std::trunc(v * 65535);
        // (int) then unsigned short in POV-Ray: modulo 2^16; NaN and far values give 0 here.
        const std::int64_t whole = std::isfinite(scaled) && std::abs(scaled) < 1e15 ? static_cast<std::int64_t>(scaled) : 0;
        samples[static_cast<std::size_t>(j) * width + i] = static_cast<std::uint16_t>(static_cast<std::uint64_t>(whole) & 0xFFFF);
      }
  } else {
    std::optional<ImageFileType> type;
    Where type_at = peek().where();
    if (peek()->kind == TokenKind::identifier) {
      type = image_file_type_from_keyword(peek()->text);
      if (type) next();
    }
    at = peek().where();
    const std::string name = parse_string("naming the height_field's image file");
    if (!type) {
      // POV-Ray takes the output file type then; the name's extension says more here.
      type = image_file_type_from_extension(name);
      type_at = at;
    }
    if (!type || *type == ImageFileType::hdr || *type == ImageFileType::exr || *type == ImageFileType::iff ||
        *type == ImageFileType::sys)
      throw NotCompiled{type_at, fmt::format("a height_field from a {} file is not supported yet (PNG, JPEG, GIF, POT, "
                                             "PGM, PPM, TGA and TIFF files are; convert the image)",
                                             type ? "'" + std::string(image_file_type_keyword(*type)) + "'"
                                                  : std::string("file of unknown type"))};
    file_type = *type;
    path = resolve_image_file(name, at, "height_field");
  }
  bool smooth = false;
  double water_level = 0;
  bool gamma_given = false;
  Where gamma_at = at;
  while (true) {
    const TokenRef t = peek();
    if (t->is_word("gamma")) {
      next();
      gamma_at = t.where();
      if (accept_word("srgb")) {
        gamma_given = true;
      } else {
        const double g = parse_float("the height_field's gamma");
        if (!(g > 0)) error(t.where(), "a height_field's gamma must be above 0");
        gamma_given = gamma_given || g != 1;
      }
    } else if (t->is_word("premultiplied")) {
      next();
      if (starts_expression(peek())) parse_float("premultiplied");  // alpha is not used
    } else if (t->is_word("smooth")) {
      next();
      smooth = true;
    } else if (t->is_word("water_level")) {
      next();
      water_level = parse_float("the height_field's water_level");
    } else if (t->is_word("hierarchy")) {
      next();
      if (starts_expression(peek())) parse_float("hierarchy");  // the block hierarchy is always used
    } else {
      break;
    }
  }
  if (gamma_given)
    warn(gamma_at, "a height_field's gamma is not supported yet: the file's values are used as they are (gamma 1)");

  if (!path.empty()) {
    Image image;
    try {
      image = read_image_file(path, file_type, true).image;
    } catch (const std::exception& e) {
      error(at, fmt::format("height_field: {}", e.what()));
    }
    if (file_type == ImageFileType::pot && image.width < 4)
      error(at, fmt::format("height_field: '{}' is too narrow for a POT file (two halves of at least 2 pixels)",
                            path.string()));
    // Row j of the field (z = j/(depth − 1)) is the image's row depth − 1 − j: the image's
    // top lies at z = 1.
    depth = image.height;
    if (file_type == ImageFileType::pot) {
      const std::vector<std::uint16_t> rows = pot_samples(image, width);
      samples.resize(rows.size());
      for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i)
          samples[static_cast<std::size_t>(j) * width + i] = rows[static_cast<std::size_t>(depth - 1 - j) * width + i];
    } else {
      width = image.width;
      samples.resize(static_cast<std::size_t>(width) * depth);
      for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i)
          samples[static_cast<std::size_t>(j) * width + i] =
              height_sample(image, i, depth - 1 - j, file_type == ImageFileType::png);
    }
  }
  HeightFieldDesc d;
  try {
    d.data = HeightFieldData::from_samples(width, depth, samples, smooth, water_level);
  } catch (const InputError& e) {
    error(keyword.where(), fmt::format("height_field: {}", e.what()));
  }
  return d;
}

}  // namespace solidray
