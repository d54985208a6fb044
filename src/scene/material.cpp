#include "scene/material.hpp"

#include <algorithm>

namespace solidray {

const ColorMap& default_color_map(PatternKind kind) {
  auto rgb = [](double r, double g, double b) { return ColorFT{Color(r, g, b)}; };
  static const ColorMap grey_ramp{{{0, rgb(0, 0, 0)}, {1, rgb(1, 1, 1)}}};
  // bozo: white up to 0.4, then hard bands of green, blue and red.
  static const ColorMap bozo{{{0.0, rgb(1, 1, 1)},
                              {0.4, rgb(1, 1, 1)},
                              {0.4, rgb(0, 1, 0)},
                              {0.6, rgb(0, 1, 0)},
                              {0.6, rgb(0, 0, 1)},
                              {0.8, rgb(0, 0, 1)},
                              {0.8, rgb(1, 0, 0)},
                              {1.0, rgb(1, 0, 0)}}};
  // marble: pale pink to red at 0.9, then a hard step to black (POV-Ray 3.7's render of
  // `marble` against the same pattern through a grey ramp: 0.89 is red, 0.91 black).
  static const ColorMap marble{
      {{0.0, rgb(0.9, 0.8, 0.8)}, {0.9, rgb(0.9, 0.08, 0.08)}, {0.9, rgb(0, 0, 0)}, {1.0, rgb(0, 0, 0)}}};
  // wood: two browns with a sharp step at 0.6.
  static const ColorMap wood{{{0.0, rgb(0.666, 0.312, 0.2)},
                              {0.6, rgb(0.666, 0.312, 0.2)},
                              {0.6, rgb(0.4, 0.133, 0.066)},
                              {1.0, rgb(0.4, 0.133, 0.066)}}};
  // agate: from white through tans to brown.
  static const ColorMap agate{{{0.0, rgb(1, 1, 1)},
                               {0.5, rgb(0.95, 0.75, 0.5)},
                               {0.5, rgb(0.9, 0.7, 0.5)},
                               {0.6, rgb(0.9, 0.7, 0.4)},
                               {0.6, rgb(1.0, 0.7, 0.4)},
                               {1.0, rgb(0.6, 0.3, 0.0)}}};
  // radial: cyan at 0 and 1, yellow at 1/3, magenta at 2/3, linear between (POV-Ray 3.7's
  // `function { pigment { radial } }` at 25 values). (A first fit from a render had it half
  // a turn round: that render's camera was mirrored, which solidray then did not do.)
  static const ColorMap radial{{{0.0, rgb(0, 1, 1)},
                                {1.0 / 3, rgb(1, 1, 0)},
                                {2.0 / 3, rgb(1, 0, 1)},
                                {1.0, rgb(0, 1, 1)}}};
  switch (kind) {
    case PatternKind::radial:
      return radial;
    case PatternKind::bozo:
      return bozo;
    case PatternKind::marble:
      return marble;
    case PatternKind::wood:
      return wood;
    case PatternKind::agate:
      return agate;
    default:
      return grey_ramp;
  }
}

const ColorMap& default_color_map(const Pattern& pattern) {
  if (pattern.kind == PatternKind::fractal && pattern.fractal.set == FractalParams::Set::mandel &&
      pattern.fractal.magnet == 0) [[unlikely]] {
    // mandel's own map, fitted to POV-Ray 3.7's `pigment { mandel 256 }` against the same
    // pattern through a grey ramp (16-bit linear renders; the fit reproduces them exactly):
    // black at 0, cyan just past it, yellow at 0.012, magenta at 0.015, back to cyan at 0.1
    // and cyan from there on (the set's inside, value 1, is cyan).
    auto rgb = [](double r, double g, double b) { return ColorFT{Color(r, g, b)}; };
    static const ColorMap mandel{{{0.0, rgb(0, 0, 0)},
                                  {0.001, rgb(0, 1, 1)},
                                  {0.012, rgb(1, 1, 0)},
                                  {0.015, rgb(1, 0, 1)},
                                  {0.1, rgb(0, 1, 1)}}};
    return mandel;
  }
  return default_color_map(pattern.kind);
}

namespace {

// The blend of a pigment map's two entries around v (the same search as ColorMap::at).
ColorFT pigment_map_at(const PigmentMap& map, double v, const Vec3& world_point, const Vec3& normal) {
  const auto& values = map.values;
  if (!(v > values.front())) return map.pigments.front().at(world_point, normal);  // also NaN
  if (v >= values.back()) return map.pigments.back().at(world_point, normal);
  const auto upper = std::upper_bound(values.begin(), values.end(), v);
  const std::size_t hi = static_cast<std::size_t>(upper - values.begin());
  const std::size_t lo = hi - 1;
  const double t = (v - values[lo]) / (values[hi] - values[lo]);
  return mix(map.pigments[lo].at(world_point, normal), map.pigments[hi].at(world_point, normal), t);
}

// `average`: Σ wᵢ·Pᵢ / Σ wᵢ over the map's entries, every channel (POV-Ray's rule; the
// values of the map are the weights, in the order written).
ColorFT average_at(const PigmentMap& map, const Vec3& world_point, const Vec3& normal) {
  ColorFT sum{Color(0.0), 0, 0};
  double total = 0;
  for (std::size_t i = 0; i < map.pigments.size(); ++i) {
    const double w = map.values[i];
    const ColorFT c = map.pigments[i].at(world_point, normal);
    sum.rgb += c.rgb * w;
    sum.filter += c.filter * w;
    sum.transmit += c.transmit * w;
    total += w;
  }
  if (total == 0) return sum;
  return {sum.rgb * (1 / total), sum.filter / total, sum.transmit / total};
}

// The layers composited, top down: what each contributes is its scattering colour
// rgb·(1 − f − t) weighted by what the layers above let through; `through` ends as the
// product of all layers' rgb·f + t.
ColorFT layered_at(const std::vector<Pigment>& layers, const Vec3& world_point, const Vec3& normal) {
  Color surface(0.0), through(1.0);
  for (auto layer = layers.rbegin(); layer != layers.rend(); ++layer) {
    const ColorFT c = layer->at(world_point, normal);
    surface += through * c.rgb * (1 - c.filter - c.transmit);
    through *= c.rgb * c.filter + Color(c.transmit);
    if (max_component(through) <= 0) break;
  }
  if (max_component(through) <= 0) return {surface, 0, 0};
  // Some light passes the whole stack: rgb = surface + through with a scalar filter
  // share f = grey(through)/grey(rgb), so rgb·(1 − f) ≈ surface and rgb·f ≈ through.
  const Color rgb = surface + through;
  const double total = greyscale(rgb);
  const double f = total > 0 ? std::clamp(greyscale(through) / total, 0.0, 1.0) : 1.0;
  return {rgb, f, 0};
}

}  // namespace

Texture::Blend Texture::blend_at(const Vec3& world_point, const Vec3& normal) const {
  // An average has no pattern (the renderer lights all its entries): its first entry.
  if (map_pattern.kind == PatternKind::average) return {&map_textures.front(), &map_textures.front(), 0.0};
  if (map_pattern.is_list()) {
    const std::size_t i = static_cast<std::size_t>(map_pattern.index(world_point));
    const Texture* entry = &map_textures[std::min(i, map_textures.size() - 1)];
    return {entry, entry, 0.0};
  }
  const double v = map_pattern.value(world_point, normal);
  if (!(v > map_values.front())) return {&map_textures.front(), &map_textures.front(), 0.0};  // also NaN
  if (v >= map_values.back()) return {&map_textures.back(), &map_textures.back(), 0.0};
  const auto upper = std::upper_bound(map_values.begin(), map_values.end(), v);
  const std::size_t hi = static_cast<std::size_t>(upper - map_values.begin());
  const std::size_t lo = hi - 1;
  return {&map_textures[lo], &map_textures[hi], (v - map_values[lo]) / (map_values[hi] - map_values[lo])};
}

void Texture::update_blended_pigment() {
  if (!mapped()) return;
  Pigment blended;
  static_cast<Pattern&>(blended) = map_pattern;
  std::vector<Pigment> pigments;
  for (const Texture& entry : map_textures) pigments.push_back(entry.pigment);
  if (map_pattern.is_list()) {
    blended.list_pigments = std::move(pigments);
  } else {
    blended.pigment_map.values = map_values;
    blended.pigment_map.pigments = std::move(pigments);
  }
  pigment = std::move(blended);
}

void Texture::transform(const Transform& t) {
  pigment.transform(t);
  normal.transform(t);
  for (Normal& lower : lower_normals) lower.transform(t);
  map_pattern.transform(t);
  for (Texture& entry : map_textures) entry.transform(t);
}

void Texture::move_with_object(const Transform& t) {
  if (!pigment.uv_mapping) pigment.transform(t);
  if (!normal.uv_mapping) normal.transform(t);
  for (Normal& lower : lower_normals)
    if (!lower.uv_mapping) lower.transform(t);
  if (!map_pattern.uv_mapping) map_pattern.transform(t);
  for (Texture& entry : map_textures) entry.move_with_object(t);
}

void set_uv_mapping(Texture& texture) {
  texture.pigment.uv_mapping = true;
  texture.normal.uv_mapping = true;
  for (Normal& lower : texture.lower_normals) lower.uv_mapping = true;
  texture.map_pattern.uv_mapping = true;
  for (Texture& entry : texture.map_textures) set_uv_mapping(entry);
}

bool uses_uv_mapping(const Texture& texture) {
  if (texture.pigment.uv_mapping || (texture.normal.uv_mapping && texture.normal.active()) ||
      (texture.mapped() && texture.map_pattern.uv_mapping))
    return true;
  if (std::any_of(texture.lower_normals.begin(), texture.lower_normals.end(),
                  [](const Normal& lower) { return lower.uv_mapping && lower.active(); }))
    return true;
  return std::any_of(texture.map_textures.begin(), texture.map_textures.end(),
                     [](const Texture& entry) { return uses_uv_mapping(entry); });
}

void add_texture_layer(Texture& base, const Texture& layer) {
  // A texture_map under further layers is reduced to its blended pigment, lit with the
  // bottom finish like every layer (the documented approximation below).
  base.map_textures.clear();
  if (base.pigment.kind != PatternKind::layered) {
    Pigment stack;
    stack.kind = PatternKind::layered;
    stack.uv_mapping = base.pigment.uv_mapping;  // the layers take the bottom layer's point
    stack.list_pigments = {base.pigment};
    base.pigment = std::move(stack);
  }
  base.pigment.list_pigments.push_back(layer.pigment);
  base.lower_finishes.push_back(base.finish);
  base.finish = layer.finish;
  base.lower_normals.push_back(base.normal);
  base.normal = layer.normal;
}

void settle_layer_finishes(Texture& texture) {
  for (Texture& entry : texture.map_textures) settle_layer_finishes(entry);
  if (texture.lower_finishes.empty()) return;
  auto tilts = [](const Normal& normal) { return normal.active(); };
  const bool own_normals = tilts(texture.normal) ||
                           std::any_of(texture.lower_normals.begin(), texture.lower_normals.end(), tilts);
  const Finish& top = texture.finish;
  const bool stacked = texture.pigment.kind == PatternKind::layered &&
                       texture.pigment.list_pigments.size() == texture.lower_finishes.size() + 1;
  const bool own_light = std::any_of(texture.lower_finishes.begin(), texture.lower_finishes.end(), [&](const Finish& f) {
    return f.phong > 0 || f.specular > 0 || f.reflects() || f.ambient != top.ambient || f.emission != top.emission ||
           f.diffuse != top.diffuse || f.diffuse_back != top.diffuse_back || f.brilliance != top.brilliance;
  });
  if (!stacked || (!own_light && !own_normals)) {
    texture.lower_finishes.clear();
    texture.lower_normals.clear();
  }
}

ColorFT Pigment::at(const Vec3& world_point, const Vec3& normal) const {
  if (kind == PatternKind::solid) return colors[0];
  if (kind == PatternKind::checker && list_pigments.empty()) {  // index(), inline for a checkered floor
    const Vec3 p = pattern_point(world_point);
    const std::size_t i = usable_pattern_point(p) ? static_cast<std::size_t>(checker_index(p)) : 0;
    return colors[std::min(i, colors.size() - 1)];
  }
  if (kind == PatternKind::layered) return layered_at(list_pigments, world_point, normal);
  if (kind == PatternKind::average) {
    if (pigment_map.empty()) return colors[0];
    // The average's own warps move the point its entries see, as in POV-Ray (the black holes
    // of its blkhole.pov example act on an average pigment).
    if (warps.empty()) return average_at(pigment_map, world_point, normal);
    return average_at(pigment_map, world_from_pattern.point(pattern_point(world_point)), normal);
  }
  if (kind == PatternKind::image_map) return image_map.at(pattern_point(world_point));
  if (is_list()) {
    const std::size_t i = static_cast<std::size_t>(index(world_point));
    if (!list_pigments.empty()) return list_pigments[std::min(i, list_pigments.size() - 1)].at(world_point, normal);
    return colors[std::min(i, colors.size() - 1)];
  }
  const double v = value(world_point, normal);
  if (!pigment_map.empty()) return pigment_map_at(pigment_map, v, world_point, normal);
  return (color_map.empty() ? default_color_map(*this) : color_map).at(v);
}

bool Pigment::can_transmit() const {
  if (kind == PatternKind::solid) return colors[0].filter > 0 || colors[0].transmit > 0;
  if (kind == PatternKind::layered)  // light passes only where every layer lets it through
    return std::all_of(list_pigments.begin(), list_pigments.end(), [](const Pigment& p) { return p.can_transmit(); });
  if (kind == PatternKind::image_map) return image_map.can_transmit();
  if (is_list()) {
    if (!list_pigments.empty())
      return std::any_of(list_pigments.begin(), list_pigments.end(), [](const Pigment& p) { return p.can_transmit(); });
    return std::any_of(colors.begin(), colors.end(), [](const ColorFT& c) { return c.filter > 0 || c.transmit > 0; });
  }
  if (!pigment_map.empty())
    return std::any_of(pigment_map.pigments.begin(), pigment_map.pigments.end(),
                       [](const Pigment& p) { return p.can_transmit(); });
  return (color_map.empty() ? default_color_map(kind) : color_map).can_transmit();
}

void Pigment::transform(const Transform& t) {
  Pattern::transform(t);
  for (Pigment& p : list_pigments) p.transform(t);
  for (Pigment& p : pigment_map.pigments) p.transform(t);
}

}  // namespace solidray
