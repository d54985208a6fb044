// image_map { [png | jpeg | gif | tga | ppm | pgm | hdr | exr] "file" [gamma G | gamma srgb]
//             [premultiplied B] [map_type 0|1|2] [once] [interpolate 0|2|4] [filter all F]
//             [transmit all T] [filter N, F] [transmit N, T] },
// and image_pattern { … } with the same items and use_alpha (filter and transmit do not
// matter to its value). The index forms set one entry of a palette image (a PNG or TGA with
// a palette, a GIF). The file is read by image/image_file.hpp as its keyword, else its
// extension, says.
// The file is found like an #include file (the scene's folder, the library paths, the
// standard include folder) and must pass the same file-access rule; it is read and decoded
// once per file and gamma, and shared by every pigment that maps it.

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "image/image.hpp"
#include "image/image_file.hpp"
#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

// The file types an image_map or image_pattern names (pot is a height field's).
std::optional<ImageFileType> image_type_keyword(const Token& t) {
  if (t.kind != TokenKind::identifier) return std::nullopt;
  const auto type = image_file_type_from_keyword(t.text);
  return type == ImageFileType::pot ? std::nullopt : type;
}

}  // namespace

std::filesystem::path Parser::resolve_image_file(const std::string& name, const Where& at, std::string_view what) {
  const std::filesystem::path path = find_file(name);
  if (path.empty()) {
    std::string looked;
    for (const auto& c : include_candidates(name)) {
      const std::filesystem::path folder = c.parent_path();
      looked += fmt::format("{}'{}'", looked.empty() ? "" : ", ", folder.empty() ? "." : folder.string());
    }
    error(at, fmt::format("cannot find the {} file \"{}\" (looked in {})", what, name, looked));
  }
  if (!may_read(path))
    error(at, fmt::format("reading '{}' is not allowed: a scene reads files only in its own folder, the library "
                          "paths and the standard include folder (--allow-path DIR permits another folder)",
                          path.string()));
  return path;
}

ImageMap Parser::parse_image_map(std::string_view keyword, const std::function<bool(const TokenRef&)>& extra_item,
                                 std::vector<Texture>* textures, Transform* moved) {
  const std::string kw(keyword);
  expect("{", kw);
  // The file type: the keyword when given, else the name's extension (as POV-Ray 3.7).
  std::optional<ImageFileType> type = image_type_keyword(*peek());
  if (type) {
    const TokenRef t = next();
    if (*type == ImageFileType::iff || *type == ImageFileType::sys)
      error(t.where(), fmt::format("{}: '{}' files are not supported (convert the image to PNG)", kw, t->text));
  }
  const Where at = peek().where();
  const std::string name = parse_string("naming the image file");
  if (!type) {
    type = image_file_type_from_extension(name);
    if (!type)
      error(at, fmt::format("{}: cannot tell the type of \"{}\" from its name; write it before the name (png, jpeg, "
                            "gif, tga, ppm, pgm, hdr or exr)",
                            kw, name));
  }

  ImageMap map;
  // The filter and transmit items in their order, for a palette image (ImageMap::palette).
  struct PaletteItem {
    bool filter = false;
    int index = -1;  // −1: all
    double value = 0;
    Where at;
  };
  std::vector<PaletteItem> palette_items;
  // The decoding: the file's own unless given. image_pattern and bump_map take the file's
  // values as they are (gamma 1), whatever the file says: measured from POV-Ray 3.7's
  // renders, where a grey of 128 gives the value (and the height) 0.502.
  std::optional<double> gamma;
  bool premultiplied = false;
  if (keyword == "image_pattern" || keyword == "bump_map") gamma = 1.0;
  // A material_map's numbers are the file's samples as they are (an unmapped image's red).
  if (textures) gamma = 1.0;
  // Scenes older than POV-Ray 3.7 (a #version below 3.7, or none) take an image_map's file
  // values as linear, whatever the file says: POV-Ray 3.7 shows a palette entry of 85 in
  // test.png as 156 under #version 3.6 (85/255 kept linear) and as 85 under #version 3.7.
  if (keyword == "image_map" && (version_set_ ? version_ < 3.7 : true)) gamma = 1.0;
  while (!accept("}")) {
    const TokenRef t = next();
    if (t->kind == TokenKind::end_of_file) error_expected(fmt::format("'}}' to close the {}", kw), t);
    const std::string_view w = t->text;
    if (t->is_symbol(",")) continue;
    if (extra_item && extra_item(t)) continue;
    if (t->is_word("gamma")) {
      if (peek()->is_word("srgb")) {
        next();
        gamma = 0.0;
      } else {
        const double g = parse_float("gamma");
        if (!(g > 0)) error(t.where(), fmt::format("an {}'s gamma must be above 0", kw));
        gamma = g;
      }
    } else if (t->is_word("map_type")) {
      const Where m = peek().where();
      const double type_number = parse_float("map_type");
      if (type_number == 0 || type_number == 1 || type_number == 2 || type_number == 5) {
        map.mapping = static_cast<ImageMapping>(static_cast<int>(type_number));
      } else if (keyword != "image_map" && type_number >= 3 && type_number <= 9 && type_number == std::floor(type_number)) {
        // POV-Ray 3.7 has no other map: its image_map refuses 3, 7 and the rest ("Invalid
        // map_type value"), while image_pattern, bump_map and material_map take them as the
        // planar map, silently (measured: map_type 3, 4, 6, 7, 8 and 9 give image_pattern's
        // planar values, 7 the same bump_map and material_map renders as 0).
        map.mapping = ImageMapping::planar;
      } else {
        error(m, fmt::format("{}: there is no map_type {} (0 planar, 1 spherical, 2 cylindrical, 5 torus)", kw, type_number));
      }
    } else if (t->is_word("once")) {
      map.once = true;
    } else if (t->is_word("interpolate")) {
      const Where m = peek().where();
      const double i = parse_float("interpolate");
      if (i != 0 && i != 2 && i != 4)
        error(m, fmt::format("{}: interpolate takes 0 (none), 2 (bilinear) or 4 (normalised distance)", kw));
      map.interpolate = i != 0;
      if (textures && map.interpolate && !warned("material_map interpolate"))
        warn_once("material_map interpolate", m,
                  "material_map: interpolate is not supported yet (the pixel holding the point chooses); ignored");
    } else if (textures && t->is_word("texture")) {
      Texture entry = default_texture();
      parse_texture_body(entry);
      textures->push_back(std::move(entry));
    } else if (auto tr = textures ? parse_transform_item(t) : std::nullopt) {
      *moved = moved->then(*tr);
    } else if (t->is_word("filter") || t->is_word("transmit")) {
      PaletteItem item;
      item.filter = t->is_word("filter");
      item.at = t.where();
      if (accept_word("all")) {
        item.value = parse_float(w);
        (item.filter ? map.filter_all : map.transmit_all) = item.value;
      } else {
        // One palette entry's: `transmit N, T`.
        const Where index_at = peek().where();
        const double index = parse_float(fmt::format("the palette index after '{}'", w));
        if (!(index >= 0 && index < 256))
          error(index_at, fmt::format("{}: a palette index is 0 to 255, not {}", kw, index));
        item.index = static_cast<int>(index);
        accept(",");
        item.value = parse_float(w);
      }
      palette_items.push_back(item);
    } else if (t->is_word("premultiplied")) {
      // The file's colours are multiplied by its alpha already (POV-Ray's `premultiplied
      // on`; a bare keyword means on).
      premultiplied = starts_expression(peek()) ? parse_float("premultiplied") != 0 : true;
    } else if (t->is_word("use_alpha")) {
      map.use_alpha = keyword == "image_pattern";  // an image_map uses its alpha anyway
    } else if (t->is_word("use_color") || t->is_word("use_colour") || t->is_word("use_index")) {
      // POV-Ray's other colour-use switches of image_pattern: its brightness is of the
      // colours (a palette image's index is not used).
    } else {
      if (textures) error_expected(fmt::format("map_type, once, interpolate, a texture, a transformation or '}}' in {}", kw), t);
      error_expected(fmt::format("gamma, map_type, once, interpolate, filter, transmit or '}}' in {}", kw), t);
    }
  }

  if (keyword == "image_pattern") {
    // Its value is a brightness (or 1 − alpha): filter and transmit do not take part.
    map.filter_all = map.transmit_all = 0;
    palette_items.clear();
  }

  const std::filesystem::path path = resolve_image_file(name, at, kw);
  std::error_code ec;
  std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (ec) key = path.string();
  // The decoded pixels depend on the type, the gamma and premultiplied: the cache is keyed by
  // them and the path, −1 standing for the file's own gamma.
  // A 3.7 scene's image_map colours are re-encoded for its working gamma (the assumed_gamma
  // given so far); image_pattern's values and older scenes' maps are not.
  const double working_gamma = keyword == "image_map" && version_set_ && version_ >= 3.7 && scene_.assumed_gamma &&
                                       *scene_.assumed_gamma > 0
                                   ? *scene_.assumed_gamma
                                   : 1.0;
  const std::pair<std::string, double> cache_key{
      fmt::format("{}|{}|{}|{}", key, image_file_type_keyword(*type), premultiplied ? 1 : 0, working_gamma),
      gamma.value_or(-1.0)};
  auto cached = image_cache_.find(cache_key);
  if (cached == image_cache_.end()) {
    SourceImage source;
    Image indices;
    try {
      source = read_image_file(path, *type);
      // A palette image's indices too, for `filter N, F` and `transmit N, T`.
      if (!source.is_float() && source.image.palette) indices = read_image_file(path, *type, true).image;
    } catch (const std::exception& e) {
      error(at, fmt::format("{}: {}", kw, e.what()));
    }
    // HDR and OpenEXR hold linear light: no gamma applies to them.
    auto pixels = std::make_shared<const ImageMapPixels>(
        source.is_float() ? decode_image_map(source.linear, premultiplied, working_gamma)
                          : decode_image_map(source.image, gamma.value_or(source.image.file_gamma),
                                             source.image.palette ? &indices : nullptr, premultiplied, working_gamma));
    cached = image_cache_.emplace(cache_key, std::move(pixels)).first;
  }
  map.pixels = cached->second;
  const auto by_index = std::find_if(palette_items.begin(), palette_items.end(),
                                     [](const PaletteItem& item) { return item.index >= 0; });
  if (by_index != palette_items.end()) {
    if (!map.pixels->has_palette()) {
      if (!warned("image_map palette " + key))
        warn_once("image_map palette " + key, by_index->at,
                  fmt::format("{}: '{} N, …' sets a palette entry, but '{}' has no palette; ignored (use "
                              "'{} all')",
                              kw, by_index->filter ? "filter" : "transmit", path.string(),
                              by_index->filter ? "filter" : "transmit"));
    } else {
      auto palette = std::make_shared<std::vector<PaletteFilterTransmit>>(256);
      for (const PaletteItem& item : palette_items) {
        for (int i = item.index < 0 ? 0 : item.index; i < (item.index < 0 ? 256 : item.index + 1); ++i) {
          PaletteFilterTransmit& entry = (*palette)[static_cast<std::size_t>(i)];
          (item.filter ? entry.filter : entry.transmit) = static_cast<float>(item.value);
        }
      }
      map.palette = std::move(palette);
    }
  }
  return map;
}

}  // namespace solidray
