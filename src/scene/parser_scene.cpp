// Scene statements: camera, light_source, background, global_settings and objects with
// their modifiers.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"
#include "scene/wave_sources.hpp"

namespace solidray {

namespace {

std::size_t children_of(const ObjectDesc& o) {
  const auto* csg = std::get_if<CsgDesc>(&o.primitive);
  return csg ? csg->children.size() : 0;
}

}  // namespace

bool is_object_keyword(std::string_view w) { return is_shape_keyword(w) || w == "object" || w == "light_source"; }

void Parser::parse_statement() {
  const TokenRef t = next();
  if (t->kind != TokenKind::identifier)
    error_expected("an object, light_source, camera, background or global_settings", t);
  const std::string_view w = t->text;
  if (w == "camera") {
    CameraDesc camera;
    camera.loc = t.loc();
    parse_camera_body(camera);
    scene_.camera = camera;
  } else if (is_object_keyword(w)) {
    if (auto object = parse_object(t)) add_to_scene(std::move(*object));
  } else if (w == "background") {
    parse_background();
  } else if (w == "sky_sphere") {
    parse_sky_sphere(t);
  } else if (w == "fog") {
    parse_fog(t);
  } else if (w == "rainbow") {
    parse_rainbow(t);
  } else if (w == "media") {
    Media media;
    parse_media_body(media);
    scene_.media.push_back(std::move(media));
  } else if (w == "global_settings") {
    parse_global_settings();
  } else if (w == "default" && peek()->is_symbol("{")) {
    directive_default(t);  // the old form of #default, which POV-Ray 3.7 still accepts
  } else if (is_reserved_word(w)) {
    error(t.where(), fmt::format("'{}' cannot start a statement; expected an object, light_source, camera, background "
                                 "or global_settings",
                                 w));
  } else if (const auto value = symbols_.find(w)) {
    if (const SceneObject* declared = value_as<SceneObject>(*value)) {
      // A declared object or light named alone is drawn as `object { Name }` is (POV-Ray 3.7
      // accepts it: measured, the same picture).
      SceneObject copy = *declared;
      if (auto* o = std::get_if<ObjectDesc>(&copy)) give_light_groups_own_bits(t, *o);
      std::visit([&](auto& o) { o.loc = t.loc(); }, copy);
      add_to_scene(std::move(copy));
    } else if (std::holds_alternative<UnsupportedValue>(*value)) {
      // A placeholder for an object solidray cannot build: warned about where it was declared.
    } else {
      error(t.where(), fmt::format("a {} identifier cannot stand alone as a statement", type_name(*value)));
    }
  } else {
    error_undefined(t);
  }
}

void Parser::add_to_scene(SceneObject&& object) {
  if (auto* o = std::get_if<ObjectDesc>(&object)) {
    if (auto* csg = std::get_if<CsgDesc>(&o->primitive); csg && !csg->lights.empty()) {
      // The lights attached to a CSG (parse_child_object hoists them all to the outermost
      // one), moved as the object was: each object that reaches the scene adds its own.
      for (const LightDesc& attached : csg->lights) {
        LightDesc light = attached;
        transform_light(light, o->world_from_object);
        add_to_scene(std::move(light));
      }
      csg->lights = {};
      if (csg->children.empty()) return;  // only lights
    }
    if (!o->texture && scene_default_texture_) o->texture = scene_default_texture_;
    scene_.objects.push_back(std::move(*o));
    return;
  }
  LightDesc& light = std::get<LightDesc>(object);
  // The light's visible shape never shadows (POV-Ray sets no_shadow on it).
  for (ObjectDesc& shape : light.looks_like) {
    shape.no_shadow = true;
    if (!shape.texture && scene_default_texture_) shape.texture = scene_default_texture_;
    scene_.objects.push_back(std::move(shape));
  }
  light.looks_like.clear();
  scene_.lights.push_back(std::move(light));
}

// `keyword { object-statement | Ident }`, the object of a light's looks_like or
// projected_through; none when it names a placeholder (warned about where it was declared).
std::optional<ObjectDesc> Parser::parse_light_object(std::string_view keyword) {
  expect("{", keyword);
  const TokenRef first = next();
  const auto value = first->kind == TokenKind::identifier ? symbols_.find(first->text) : nullptr;
  std::optional<ObjectDesc> shape;
  if (value && value_as<SceneObject>(*value) && std::holds_alternative<ObjectDesc>(*value_as<SceneObject>(*value))) {
    shape = std::get<ObjectDesc>(*value_as<SceneObject>(*value));
    shape->loc = first.loc();
  } else if (value && std::holds_alternative<UnsupportedValue>(*value)) {
    skip_to_block_end(keyword);
    return std::nullopt;
  } else if (first->kind == TokenKind::identifier && first->text != "light_source" &&
             is_object_keyword(first->text)) {
    if (auto parsed = parse_object(first); parsed && std::holds_alternative<ObjectDesc>(*parsed))
      shape = std::get<ObjectDesc>(std::move(*parsed));
  } else if (first->kind == TokenKind::identifier && !value && !is_reserved_word(first->text)) {
    error_undefined(first);
  } else {
    error_expected(fmt::format("an object in {} {{ }}", keyword), first);
  }
  expect("}", fmt::format("the {} object", keyword));
  return shape;
}

// looks_like { object-statement | Ident }: the object is written around the origin and moved
// to where the light is now; transformations written after it move both.
void Parser::parse_looks_like(TokenRef keyword, LightDesc& light) {
  if (!light.looks_like.empty()) error(keyword.where(), "a light_source has at most one looks_like");
  std::optional<ObjectDesc> shape = parse_light_object("looks_like");
  if (!shape) return;
  transform_object(*shape, Transform::translate(light.position));
  light.looks_like.push_back(std::move(*shape));
}

// projected_through { object-statement | Ident }: the object stays where it is written (not
// moved to the light, unlike looks_like); transformations written after it move both, as
// POV-Ray's do (measured: a light translated after its projected_through moves its spot
// with it). A later projected_through replaces an earlier one.
void Parser::parse_projected_through(LightDesc& light) {
  std::optional<ObjectDesc> shape = parse_light_object("projected_through");
  light.projected_through.clear();
  if (shape) light.projected_through.push_back(std::move(*shape));
}

// camera { [Ident] [projection] location look_at direction up right sky angle vertical_angle
//          [transformations] } — stored as written; the builder applies POV-Ray's fixed order.
void Parser::parse_camera_body(CameraDesc& camera) {
  expect("{", "camera");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("a camera item or '}'", t);
    const std::string_view w = t->text;
    if (w == "location")
      camera.location = parse_vector("location");
    else if (w == "look_at")
      camera.look_at = parse_vector("look_at");
    else if (w == "direction")
      camera.direction = parse_vector("direction");
    else if (w == "up") {
      camera.up = parse_vector("up");
      camera.had_up = true;
    } else if (w == "right") {
      camera.right = parse_vector("right");
      camera.had_right = true;
    } else if (w == "sky")
      camera.sky = parse_vector("sky");
    else if (w == "angle") {
      // POV-Ray's mesh camera has no angle ("No matching } in 'camera', angle found").
      if (camera.type == "mesh_camera") error(t.where(), "a mesh_camera takes no angle");
      camera.angle = parse_float("angle");
      if (accept(",")) camera.angle2 = parse_float("the vertical angle");  // spherical camera: angle H, V
    }
    else if (w == "vertical_angle")
      camera.vertical_angle = parse_float("vertical_angle");
    else if (w == "perspective" || w == "orthographic") {
      camera.type.reset();
      camera.orthographic = w == "orthographic";
    } else if (w == "spherical" || w == "fisheye" || w == "ultra_wide_angle" || w == "panoramic" || w == "cylinder" ||
               w == "omnimax") {
      camera.type = w;
      camera.orthographic = false;
      if (w == "cylinder") {
        // POV-Ray truncates the number: `cylinder 2.7` is type 2.
        const Where m = peek().where();
        const double n = parse_float("the cylinder camera type");
        if (!(n >= 1 && n < 5)) error(m, fmt::format("there is no cylinder camera type {} (1 to 4)", n));
        camera.cylinder_type = static_cast<int>(n);
      }
    } else if (w == "aperture") {
      camera.aperture = parse_float("aperture");
    } else if (w == "blur_samples") {
      // blur_samples [Min,] Max: POV-Ray rejects a count below 1 and a minimum above the maximum.
      const Where m = peek().where();
      const double first = parse_float("blur_samples");
      std::optional<double> second;
      if (accept(",")) second = parse_float("the maximum of blur_samples");
      const double max = second.value_or(first);
      if (!(first >= 1 && max >= 1 && max <= 1e6))
        error(m, fmt::format("there must be 1 to 1000000 focal blur samples, not {}", second ? std::min(first, max) : max));
      if (second && first > max)
        error(m, fmt::format("blur_samples' minimum {} is larger than its maximum {}", first, max));
      camera.blur_samples_max = static_cast<int>(max);
      if (second) camera.blur_samples_min = static_cast<int>(first);
    } else if (w == "focal_point") {
      camera.focal_point = parse_vector("focal_point");
    } else if (w == "confidence") {
      const Where m = peek().where();
      const double c = parse_float("confidence");
      // POV-Ray: "Illegal confidence value. Default is used." for 0, 1 and outside.
      if (c > 0 && c < 1)
        camera.confidence = c;
      else
        warn(m, fmt::format("a camera's confidence must lie between 0 and 1, not {}; the default 0.9 is used", c));
    } else if (w == "variance") {
      const Where m = peek().where();
      const double v = parse_float("variance");
      if (v >= 0)
        camera.variance = v;
      else
        warn(m, fmt::format("a camera's variance must not be negative ({}); the default 1/128 is used", v));
    } else if (w == "normal") {
      Normal normal;
      parse_normal_body(normal);
      camera.normal = std::move(normal);
    } else if (w == "bokeh") {
      // bokeh { pigment { … } }: a later one replaces an earlier one.
      expect("{", "bokeh");
      const TokenRef p = next();
      if (!p->is_word("pigment")) error_expected("pigment { … } in bokeh { }", p);
      Pigment pigment;
      parse_pigment_body(pigment);
      expect("}", "the bokeh's pigment");
      camera.bokeh = std::move(pigment);
      camera.bokeh_loc = t.loc();
    } else if (w == "mesh_camera") {
      camera.type = w;
      camera.orthographic = false;
      camera.mesh_camera = std::make_shared<const MeshCameraDesc>(parse_mesh_camera_body());
    } else if (auto tr = parse_transform_item(t))
      camera.transform = camera.transform.then(*tr);
    else if (const auto value = symbols_.find(w); value && value_as<CameraDesc>(*value)) {
      const SourceLoc loc = camera.loc;
      camera = *value_as<CameraDesc>(*value);
      camera.loc = loc;
    } else if (is_reserved_word(w) && !is_object_keyword(w))
      skip_unsupported(t, "camera");
    else if (!value && !is_reserved_word(w))
      error_undefined(t);
    else
      error_expected("a camera item or '}'", t);
  }
}

void Parser::parse_background() {
  expect("{", "background");
  scene_.background = parse_color("background");
  expect("}", "the background colour");
}

// sky_sphere { [Ident] [pigment {…}]… [transformations] }. A later sky_sphere replaces an
// earlier one, as in POV-Ray. Its `emission` (POV-Ray 3.8) is not in 3.7 and not accepted.
void Parser::parse_sky_sphere(TokenRef keyword) {
  SkySphereDesc sky;
  sky.loc = keyword.loc();
  parse_sky_sphere_body(sky);
  if (sky.pigments.empty()) {
    warn(keyword.where(), "sky_sphere without a pigment has no effect; ignored");
    return;
  }
  scene_.sky_sphere = std::move(sky);
}

// The block of a sky_sphere statement or declaration. A declared sky (skies.inc's S_Cloud1)
// named inside replaces what came before it; later pigments are layered on top of its
// pigments and later transformations move them all, as every sky transformation does.
void Parser::parse_sky_sphere_body(SkySphereDesc& sky) {
  expect("{", "sky_sphere");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind != TokenKind::identifier) error_expected("a pigment, a transformation or '}' in sky_sphere", t);
    const std::string_view w = t->text;
    if (w == "pigment") {
      Pigment pigment;
      parse_pigment_body(pigment);
      sky.pigments.push_back(std::move(pigment));
    } else if (auto tr = parse_transform_item(t)) {
      sky.world_from_sky = sky.world_from_sky.then(*tr);
    } else if (const auto value = symbols_.find(w); value && value_as<SkySphereDesc>(*value)) {
      const SourceLoc loc = sky.loc;
      sky = *value_as<SkySphereDesc>(*value);
      sky.loc = loc;
    } else if (is_object_keyword(w) || w == "camera" || w == "background" ||
               w == "global_settings" || w == "sky_sphere") {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "sky_sphere");
    } else if (!value) {
      error_undefined(t);
    } else {
      error_expected("a pigment, a transformation or '}' in sky_sphere", t);
    }
  }
}

// global_settings { assumed_gamma G  ambient_light C  max_trace_level N  number_of_waves N … };
// any other setting is skipped with one warning.
void Parser::parse_global_settings() {
  expect("{", "global_settings");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("a global setting or '}'", t);
    const std::string_view w = t->text;
    if (w == "assumed_gamma") {
      scene_.assumed_gamma = parse_float("assumed_gamma");
    } else if (w == "ambient_light") {
      scene_.ambient_light = parse_color("ambient_light").rgb;
    } else if (w == "irid_wavelength") {
      // Filter and transmit are ignored, as in POV-Ray.
      scene_.irid_wavelength = parse_color("irid_wavelength").rgb;
    } else if (w == "adc_bailout") {
      scene_.adc_bailout = parse_float("adc_bailout");
    } else if (w == "max_trace_level") {
      const double n = parse_float("max_trace_level");
      if (n < 1 || n > 256) warn(t.where(), "max_trace_level outside 1…256; clamped");
      scene_.max_trace_level = static_cast<int>(std::clamp(n, 1.0, 256.0));
    } else if (w == "number_of_waves") {
      // POV-Ray's count applies to every ripples and waves pattern of the scene; solidray's
      // patterns take the count in force when they are read, so a count written after such
      // a pattern is warned about (POV-Ray's own scenes set it first).
      const Where at = peek().where();
      // Truncated, and at least 1 (measured: POV-Ray draws 2.7 as 2, and 0 or −1 as 1).
      const double n = parse_float("number_of_waves");
      if (!(std::abs(n) < 2147483648.0)) error(at, fmt::format("number_of_waves must be below 2³¹, not {}", n));
      if (n < 1) warn(at, fmt::format("number_of_waves {} is taken as 1, as POV-Ray does", n));
      const int count = std::max(1, static_cast<int>(n));
      if (wave_pattern_read_ && count != number_of_waves_)
        warn(t.where(),
             "number_of_waves after a ripples or waves pattern: solidray applies it only to the patterns that follow");
      if (count > static_cast<int>(measured_wave_sources.size()))
        warn(at, fmt::format("number_of_waves {}: the sources past POV-Ray's first {} (the ones measured) are "
                             "solidray's own",
                             count, measured_wave_sources.size()));
      number_of_waves_ = count;
    } else if (w == "radiosity") {
      RadiositySettings radiosity = scene_.radiosity.value_or(RadiositySettings{});
      parse_radiosity_body(radiosity);
      scene_.radiosity = radiosity;
    } else if (w == "mm_per_unit") {
      parse_mm_per_unit(scene_.subsurface);
    } else if (w == "subsurface") {
      parse_subsurface_settings(scene_.subsurface);
    } else if (w == "charset") {
      // How text objects read the bytes of their strings: solidray always decodes UTF-8.
      const TokenRef set = next();
      if (!set->is_word("utf8") && !set->is_word("ascii") && !set->is_word("sys"))
        error_expected("utf8, ascii or sys after charset", set);
      if (!set->is_word("utf8"))
        warn_once("charset", set.where(),
                  fmt::format("'charset {}' is not supported: strings are read as UTF-8 (which ASCII text is too)",
                              set->text));
    } else if (w == "hf_gray_16") {
      // POV-Ray 3.7 ignores it too, with this advice (its images are the same bytes with it).
      if (starts_expression(peek())) parse_float("hf_gray_16");
      warn_once("hf_gray_16", t.where(),
                "'hf_gray_16' is ignored, as in POV-Ray 3.7: grey output is asked for on the command line "
                "(+FNg, --grayscale) or in an INI file (Grayscale_Output=on)");
    } else if (w == "photons") {
      PhotonSettings photons = scene_.photons.value_or(PhotonSettings{});
      parse_photons_body(photons);
      scene_.photons = photons;
    } else if (is_reserved_word(w) && !is_object_keyword(w)) {
      skip_unsupported(t, "global_settings");
    } else if (!is_reserved_word(w) && !symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("a global setting or '}'", t);
    }
  }
}

std::optional<SceneObject> Parser::parse_object(TokenRef keyword) {
  const std::string_view w = keyword->text;
  assert(is_object_keyword(w));  // callers look at the keyword first
  const NestingGuard guard(*this, keyword.where());
  const LessCompares compares(*this, false);  // an object's values, even in a macro's arguments
  expect("{", w);
  SceneObject object;
  if (w == "light_source") {
    LightDesc light;
    light.loc = keyword.loc();
    const TokenRef first = peek();
    const auto value = first->kind == TokenKind::identifier ? symbols_.find(first->text) : nullptr;
    const auto* declared = value ? value_as<SceneObject>(*value) : nullptr;
    if (declared && std::holds_alternative<LightDesc>(*declared)) {
      next();  // light_source { DeclaredLight modifiers }
      light = std::get<LightDesc>(*declared);
      light.loc = keyword.loc();
    } else {
      light.position = parse_vector("the light position");
      accept(",");
      light.color = parse_color("the light colour").rgb;
    }
    object = light;
  } else if (is_shape_keyword(w)) {
    ObjectDesc o;
    o.loc = keyword.loc();
    try {
      parse_shape_parameters(keyword, o);
    } catch (const NotCompiled& e) {
      // An isosurface whose function solidray cannot compile yet, a prism of a spline kind
      // it does not draw: left out, as such objects were before they were drawn at all.
      // Once per place: a macro that makes one 300 times (stackerday.pov's blank texts)
      // says it once.
      const std::string message = fmt::format("{}; this {} is left out", e.what, w);
      warn_once(fmt::format("left out {} {} {}", static_cast<const void*>(e.at.file), e.at.offset, message), e.at,
                message);
      skip_to_block_end(w);
      next();
      return std::nullopt;
    }
    object = std::move(o);
  } else {
    // object { Ident | object-statement  modifiers }
    const TokenRef first = next();
    const auto value = first->kind == TokenKind::identifier ? symbols_.find(first->text) : nullptr;
    if (value && value_as<SceneObject>(*value)) {
      object = *value_as<SceneObject>(*value);
      if (auto* copy = std::get_if<ObjectDesc>(&object)) give_light_groups_own_bits(first, *copy);
    } else if (value && std::holds_alternative<UnsupportedValue>(*value)) {
      skip_to_block_end("object");  // warned about where it was declared
      next();
      return std::nullopt;
    } else if (first->kind == TokenKind::identifier &&
               is_object_keyword(first->text)) {
      auto inner = parse_object(first);
      if (!inner) {
        skip_to_block_end("object");
        next();
        return std::nullopt;
      }
      object = std::move(*inner);
    } else if (first->kind == TokenKind::identifier && !value && !is_reserved_word(first->text)) {
      error_undefined(first);
    } else {
      error_expected("an object identifier or an object after 'object {'", first);
    }
    // The instance is reported where it is written.
    std::visit([&](auto& o) { o.loc = keyword.loc(); }, object);
  }
  if (auto* light = std::get_if<LightDesc>(&object)) {
    parse_light_modifiers(*light);
  } else {
    ObjectDesc& o = std::get<ObjectDesc>(object);
    const std::size_t children_before = children_of(o);
    int skipped = 0;
    parse_object_modifiers(o, &skipped);
    if (const auto* csg = std::get_if<CsgDesc>(&o.primitive); csg && csg->light_group && w == "light_group")
      finish_light_group(keyword, o);
    // A CSG object needs objects to combine (an `object { Ident }` copy may add none).
    if (const auto* csg = std::get_if<CsgDesc>(&o.primitive); csg && is_csg_keyword(w)) {
      // Only lights: valid, as in POV-Ray (a union of spotlights moved as one, media2.pov).
      // add_to_scene and parse_child_object take the lights and leave the empty CSG out.
      if (csg->children.empty() && !csg->lights.empty()) return object;
      if (csg->children.empty() && skipped > 0) {
        // Only objects that were left out (already warned about): a placeholder.
        warn(keyword.where(), fmt::format("'{}' holds no object solidray can build yet; ignored", w));
        return std::nullopt;
      }
      if (csg->children.empty()) {
        // POV-Ray 3.7 warns ("Should have at least 2 objects in csg") and goes on; the
        // object draws nothing (templates/Include/10_Include_File_Template_declare
        // declares an empty union to fill in).
        warn(keyword.where(), fmt::format("'{}' holds no object; ignored", w));
        return std::nullopt;
      }
      if (csg->children.size() == 1 && children_before == 0 && csg->lights.empty())  // (lights: attached to it)
        warn(keyword.where(), fmt::format("'{}' of a single object: it is just that object", w));
    }
  }
  return object;
}

namespace {

// Adds a light group's bit to an object and everything inside it. The lights outside every
// group reach the object only if each group around it has global_lights on (POV-Ray: an
// inner group with global_lights on takes the outer group's lights, not the scene's, when
// the outer one has it off).
void join_light_group(ObjectDesc& object, std::uint64_t bit, bool global_lights) {
  object.global_lights = object.global_lights && global_lights;
  object.light_groups |= bit;
  if (auto* csg = std::get_if<CsgDesc>(&object.primitive))
    if (!csg->children.empty())
      for (ObjectDesc& child : csg->children.mutate()) join_light_group(child, bit, global_lights);
}

}  // namespace

// POV-Ray's light_group: a union whose lights light only the objects in it (an inner group's
// objects also take the outer group's lights: the outer bit goes on them too), and whose
// objects the lights outside every group light only with `global_lights on` (off by
// default, as POV-Ray's renders show; see join_light_group for nested groups). Each block read
// takes a bit of its own, and so does each copy of a declared group (give_light_groups_own_bits).
// Up to 64 groups; more are lit as ordinary unions, warned.
namespace {

// Every light-group bit an object, its parts and its lights carry.
std::uint64_t light_group_bits(const ObjectDesc& object) {
  std::uint64_t bits = object.light_groups;
  if (const auto* csg = std::get_if<CsgDesc>(&object.primitive)) {
    for (const LightDesc& light : csg->lights) bits |= light.light_group;
    for (const ObjectDesc& child : csg->children) bits |= light_group_bits(child);
  }
  return bits;
}

// Replaces each bit of `from` by the bit of the same position in `to` (old → new, 64 pairs).
std::uint64_t remapped(std::uint64_t bits, const std::array<std::uint64_t, 64>& to) {
  std::uint64_t out = 0;
  for (int i = 0; i < 64; ++i)
    if (bits >> i & 1u) out |= to[std::size_t(i)];
  return out;
}

void remap_light_groups(ObjectDesc& object, const std::array<std::uint64_t, 64>& to) {
  object.light_groups = remapped(object.light_groups, to);
  if (auto* csg = std::get_if<CsgDesc>(&object.primitive)) {
    if (!csg->lights.empty())
      for (LightDesc& light : csg->lights.mutate()) light.light_group = remapped(light.light_group, to);
    if (!csg->children.empty())
      for (ObjectDesc& child : csg->children.mutate()) remap_light_groups(child, to);
  }
}

}  // namespace

// A copy of a declared object (`object { Lamp }`) that holds light groups gets groups of its
// own: POV-Ray lights each copy's objects by that copy's lights only (two copies of a lamp
// group do not light each other's shades). Out of bits (64 groups), the copy keeps sharing
// its original's, with the warning finish_light_group gives.
void Parser::give_light_groups_own_bits(TokenRef at, ObjectDesc& copy) {
  const std::uint64_t bits = light_group_bits(copy);
  if (bits == 0) return;
  std::array<std::uint64_t, 64> to{};
  for (int i = 0; i < 64; ++i) {
    if (!(bits >> i & 1u)) continue;
    if (light_groups_ >= 64) {
      warn_once("light groups", at.where(), "more than 64 light_group blocks: the rest light every object, as unions would");
      return;
    }
    to[std::size_t(i)] = std::uint64_t{1} << light_groups_++;
  }
  remap_light_groups(copy, to);
}

void Parser::finish_light_group(TokenRef keyword, ObjectDesc& group) {
  auto& csg = std::get<CsgDesc>(group.primitive);
  if (light_groups_ >= 64) {
    warn_once("light groups", keyword.where(),
              "more than 64 light_group blocks: the rest light every object, as unions would");
    return;
  }
  const std::uint64_t bit = std::uint64_t{1} << light_groups_++;
  if (!csg.lights.empty())
    for (LightDesc& light : csg.lights.mutate())
      if (light.light_group == 0) light.light_group = bit;  // (a nested group's keep theirs)
  if (!csg.children.empty())
    for (ObjectDesc& child : csg.children.mutate()) join_light_group(child, bit, csg.global_lights);
}

void Parser::parse_object_modifiers(ObjectDesc& object, int* skipped_children) {
  bool has_texture_statement = false;
  // `uv_mapping` as an object modifier: every pattern of the texture written after it in
  // this object is uv-mapped, as with `texture { uv_mapping … }`. POV-Ray refuses it after
  // a texture ("uv_mapping must be specified before texture"), so it is applied to the
  // whole texture before each transformation (a uv-mapped pattern does not move with the
  // object) and once the modifiers end.
  bool uv_mapped = false;
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) {
      if (uv_mapped && object.texture) set_uv_mapping(*object.texture);
      return;
    }
    if (t->kind != TokenKind::identifier) error_expected("an object modifier or '}'", t);
    const std::string_view w = t->text;
    if (auto tr = parse_transform_item(t)) {
      if (uv_mapped && object.texture) set_uv_mapping(*object.texture);
      transform_object(object, *tr);
    } else if (w == "pigment") {
      parse_pigment_body(texture_of(object).pigment);
    } else if (w == "finish") {
      parse_finish_body(texture_of(object).finish);
    } else if (w == "normal") {
      parse_normal_body(texture_of(object).normal);
    } else if (w == "texture") {
      Texture texture = default_texture();
      parse_texture_body(texture);
      if (has_texture_statement && object.texture) {
        add_texture_layer(*object.texture, texture);
      } else {
        object.texture = std::move(texture);
        has_texture_statement = true;
      }
    } else if (w == "interior_texture") {
      // One texture block's body (POV-Ray takes no layers here).
      Texture texture = default_texture();
      expect("{", "interior_texture");
      parse_texture_items(texture, "}");
      next();
      object.interior_texture = std::move(texture);
    } else if (w == "interior") {
      Interior interior = object.interior.value_or(Interior{});
      parse_interior_body(interior);
      object.interior = interior;
    } else if (w == "material") {
      Material material;
      parse_material_body(material);
      if (material.texture) {
        object.texture = std::move(*material.texture);
        has_texture_statement = true;
      }
      if (material.interior_texture) object.interior_texture = std::move(*material.interior_texture);
      if (material.interior) object.interior = material.interior;
    } else if (w == "uv_mapping") {
      if (object.texture) error(t.where(), "'uv_mapping' must come before the object's texture (as in POV-Ray)");
      uv_mapped = true;
    } else if (w == "no_shadow") {
      object.no_shadow = true;
    } else if (w == "no_image" || w == "no_reflection") {
      // `no_image [on|off]`: camera rays (and what they refract into) pass it by;
      // `no_reflection`: rays after a reflection do. Shadows are cast either way.
      const bool on = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float(w) != 0 : true;
      const std::uint8_t bit = w == "no_image" ? 1 : 2;
      object.hidden_from = on ? (object.hidden_from | bit) : (object.hidden_from & ~bit);
    } else if (w == "double_illuminate") {
      object.double_illuminate = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float(w) != 0 : true;
    } else if (w == "no_radiosity") {
      object.no_radiosity = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float(w) != 0 : true;
    } else if (w == "radiosity") {
      parse_object_radiosity(t);  // parser_radiosity.cpp
    } else if (w == "photons") {
      ObjectPhotons photons = object.photons.value_or(ObjectPhotons{});
      parse_object_photons(photons);  // parser_photons.cpp
      object.photons = photons;
    } else if (w == "inverse") {
      object.inverse = !object.inverse;
    } else if (auto* group = std::get_if<CsgDesc>(&object.primitive); group && group->light_group && w == "global_lights") {
      group->global_lights = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float(w) != 0 : true;
    } else if (auto* csg = std::get_if<CsgDesc>(&object.primitive);
               csg && (is_object_keyword(w))) {
      if (auto child = parse_child_object(t, object, &csg->lights))
        csg->children.push_back(std::move(*child));
      else if (skipped_children)
        ++*skipped_children;
    } else if (w == "clipped_by") {
      parse_object_list(t, object, &object.clipped_by);
    } else if (w == "bounded_by") {
      parse_object_list(t, object, &object.bounded_by);  // the builder keeps it where POV-Ray does
    } else if (w == "open") {
      if (auto* c = std::get_if<CylinderDesc>(&object.primitive))
        c->open = true;
      else if (auto* k = std::get_if<ConeDesc>(&object.primitive))
        k->open = true;
      else if (auto* l = std::get_if<LemonDesc>(&object.primitive))
        l->open = true;
      else
        warn(t.where(), "'open' has no effect on this object; ignored");
    } else if (auto* u = std::get_if<CsgDesc>(&object.primitive); u && u->kind == CsgDesc::Kind::union_ && w == "split_union") {
      // split_union [on|off]: only what it does to bounded_by is drawn (builder.cpp, bound()).
      u->split_union = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float(w) != 0 : true;
    } else if (w == "sturm") {
      if (auto* torus = std::get_if<TorusDesc>(&object.primitive)) torus->sturm = true;
      if (auto* poly = std::get_if<PolyDesc>(&object.primitive)) poly->sturm = true;
      if (peek()->kind == TokenKind::number) parse_float("sturm");  // sturm on|off
    } else if (w == "hollow") {
      // Lets fog reach rays inside the object (hollow on|off; alone: on).
      object.hollow = starts_expression(peek()) ? parse_float("hollow") != 0 : true;
    } else if (is_object_keyword(w) || w == "camera" || w == "background" ||
               w == "global_settings" || w == "fog" || w == "rainbow") {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "object");
    } else if (!symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("an object modifier or '}'", t);
    }
  }
}

// What POV-Ray 3.7 checks of `circular` and `orient` at a light's closing brace, `at`
// (measured with its parser: the warnings and the error come at that brace, the axes'
// lengths compared exactly, after the light's transformations). `orient` makes the light
// circular (the builder does that), so an orient-made circle with one sample along an axis
// is only warned about, where a written `circular` with one sample along its second axis is
// POV-Ray's error (one along the first alone is accepted).
void Parser::check_area_light_flags(const LightDesc& light, const Where& at) {
  if (!light.area) return;
  const AreaLightDesc& a = *light.area;
  if (a.orient) {
    if (!a.circular) warn(at, "orient can only be used with circular area lights; this area light is now circular");
    if (length(a.axis1) != length(a.axis2))
      warn(at, "with orient the two axes of the area light must be of equal length; only the length of the first "
               "axis is used");
    if (a.size1 != a.size2) warn(at, "with orient the two sample counts of the area light should be equal");
  }
  if (a.circular && a.size2 <= 1)
    error(at, "a circular area light must have more than 1 point along its second axis (POV-Ray 3.7: \"Circular "
              "area light must have more than 1 point per axis\")");
  if (a.orient && !a.circular && (a.size1 <= 1 || a.size2 <= 1))
    warn(at, "circular area lights must have more than one sample along each axis");
}

void Parser::parse_light_modifiers(LightDesc& light) {
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) {
      check_area_light_flags(light, t.where());
      return;
    }
    if (t->kind != TokenKind::identifier) error_expected("a light_source modifier or '}'", t);
    const std::string_view w = t->text;
    if (auto tr = parse_transform_item(t)) {
      transform_light(light, *tr);
    } else if (w == "shadowless") {
      light.shadowless = true;
    } else if (w == "photons") {
      parse_light_photons(light);  // parser_photons.cpp
    } else if (w == "media_interaction" || w == "media_attenuation") {
      // [Bool]: alone, on.
      const bool on = starts_expression(peek()) ? parse_float(w) != 0 : true;
      (w == "media_interaction" ? light.media_interaction : light.media_attenuation) = on;
    } else if (w == "spotlight") {
      light.kind = LightKind::spotlight;
    } else if (w == "parallel") {
      light.kind = LightKind::parallel;
    } else if (w == "point_at") {
      light.point_at = parse_vector("point_at");
    } else if (w == "radius") {
      light.radius = parse_float("radius");
    } else if (w == "falloff") {
      light.falloff = parse_float("falloff");
    } else if (w == "tightness") {
      light.tightness = parse_float("tightness");
    } else if (w == "fade_distance") {
      light.fade_distance = parse_float("fade_distance");
    } else if (w == "fade_power") {
      light.fade_power = parse_float("fade_power");
    } else if (w == "area_light") {
      AreaLightDesc area = light.area.value_or(AreaLightDesc{});
      area.axis1 = parse_vector("area_light");
      accept(",");
      area.axis2 = parse_vector("area_light");
      accept(",");
      const Where at = peek().where();
      const double n1 = parse_float("area_light");
      accept(",");
      const double n2 = parse_float("area_light");
      if (!(n1 >= 1 && n2 >= 1)) error(at, "area_light needs at least one sample along each axis");
      area.size1 = static_cast<int>(std::min(n1, 64.0));
      area.size2 = static_cast<int>(std::min(n2, 64.0));
      if (n1 > 64 || n2 > 64) warn(at, "area_light sample counts above 64 are reduced to 64");
      area.written = true;
      light.area = area;
    } else if (w == "adaptive" || w == "jitter" || w == "circular" || w == "orient") {
      AreaLightDesc area = light.area.value_or(AreaLightDesc{});
      if (w == "adaptive") area.adaptive = static_cast<int>(parse_float("adaptive"));
      if (w == "jitter") area.jitter = true;
      if (w == "circular") area.circular = true;
      if (w == "orient") area.orient = true;
      if ((w == "circular" || w == "orient") && !area.written)
        warn(t.where(), fmt::format("{} only affects area_light (POV-Ray 3.7 warns so; write it after area_light)", w));
      light.area = area;
    } else if (w == "area_illumination") {
      // [Bool]: alone, on (as media_interaction).
      light.area_illumination = starts_expression(peek()) ? parse_float(w) != 0 : true;
    } else if (w == "cylinder") {
      light.kind = LightKind::cylinder;
    } else if (w == "looks_like") {
      parse_looks_like(t, light);
    } else if (w == "projected_through") {
      parse_projected_through(light);
    } else if (w == "color" || w == "colour") {
      light.color = parse_color_value(t).as_color().rgb;
    } else if (is_object_keyword(w) || w == "camera") {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "light_source");
    } else if (!symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("a light_source modifier or '}'", t);
    }
  }
}

}  // namespace solidray
