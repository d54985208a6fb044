#include "scene/parser_keywords.hpp"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "scene/token.hpp"

namespace solidray {

namespace {

// Sorted, so that lookup is a binary search.
// clang-format off
constexpr std::array kReservedWords = std::to_array<std::string_view>({
    "aa_level", "aa_threshold", "abs", "absorption", "accuracy", "acos", "acosh", "adaptive", "adc_bailout",
    "agate", "agate_turb", "albedo", "all", "all_intersections", "alpha", "altitude", "always_sample",
    "ambient", "ambient_light", "angle", "aoi", "aperture", "append", "arc_angle", "area_illumination",
    "area_light", "array", "asc", "ascii", "asin", "asinh", "assumed_gamma", "atan", "atan2", "atanh",
    "autostop", "average", "b_spline", "background", "bezier_spline", "bicubic_patch", "bitwise_and",
    "bitwise_or", "bitwise_xor", "black_hole", "blob", "blue", "blur_samples", "bokeh", "bounded_by", "box",
    "boxed", "bozo", "brick", "brick_size", "brightness", "brilliance", "bump_map", "bump_size", "bumps",
    "camera", "caustics", "ceil", "cells", "charset", "checker", "chr", "circular", "clipped_by", "clock",
    "clock_delta", "clock_on", "collect", "color", "color_map", "colour", "colour_map", "component",
    "composite", "concat", "cone", "confidence", "conic_sweep", "conserve_energy", "contained_by", "control0",
    "control1", "coords", "cos", "cosh", "count", "crackle", "crand", "cube", "cubic", "cubic_spline",
    "cubic_wave", "cutaway_textures", "cylinder", "cylindrical", "datetime", "defined", "degrees", "density",
    "density_file", "density_map", "dents", "deprecated", "df3", "difference", "diffuse", "dimension_size",
    "dimensions", "direction", "disc", "dispersion", "dispersion_samples", "dist_exp", "distance", "div",
    "double_illuminate", "eccentricity", "emission", "error_bound", "evaluate", "exp", "expand_thresholds",
    "exponent", "exterior", "extinction", "face_indices", "facets", "fade_color", "fade_colour",
    "fade_distance", "fade_power", "falloff", "falloff_angle", "false", "file_exists", "filter", "final_clock",
    "final_frame", "finish", "fisheye", "flatness", "flip", "floor", "focal_point", "fog", "fog_alt",
    "fog_offset", "fog_type", "form", "frame_number", "frequency", "fresnel", "function", "gamma", "gather",
    "gif", "global_lights", "global_settings", "gradient", "granite", "gray", "gray_threshold", "green", "grey",
    "height_field", "hexagon", "hf_gray_16", "hierarchy", "hollow", "hypercomplex", "iff", "image_height",
    "image_map", "image_pattern", "image_width", "importance", "initial_clock", "initial_frame", "inside",
    "inside_vector", "int", "interior", "interior_texture", "internal", "interpolate", "intersection",
    "intervals", "inverse", "ior", "irid", "irid_wavelength", "isosurface", "jitter", "jpeg", "julia",
    "julia_fractal", "lambda", "lathe", "lemon", "leopard", "light_group", "light_source", "linear_spline",
    "linear_sweep", "ln", "load_file", "location", "log", "look_at", "looks_like", "low_error_factor", "magnet",
    "major_radius", "mandel", "map_type", "marble", "material", "material_map", "matrix", "max", "max_extent",
    "max_gradient", "max_intersections", "max_iteration", "max_sample", "max_trace", "max_trace_level",
    "maximum_reuse", "media", "media_attenuation", "media_interaction", "merge", "mesh", "mesh2", "metallic",
    "method", "metric", "min", "min_extent", "minimum_reuse", "mm_per_unit", "mod", "mortar", "natural_spline",
    "nearest_count", "no", "no_bump_scale", "no_image", "no_radiosity", "no_reflection", "no_shadow",
    "noise_generator", "normal", "normal_indices", "normal_map", "normal_vectors", "now", "number_of_sides",
    "number_of_tiles", "number_of_waves",
    "nurbs_patch", "object", "octaves", "off", "offset", "omega", "omnimax", "on", "once", "onion", "open",
    "orient", "orientation", "orthographic", "ovus", "panoramic", "parallel", "parametric", "pass_through",
    "pattern", "pavement", "perspective", "pgm", "phase", "phong", "phong_size", "photons", "pi", "pigment",
    "pigment_map", "pigment_pattern", "planar", "plane", "png", "point_at", "poly", "poly_wave", "polygon",
    "polynomial", "pot", "pow", "ppm", "precision", "precompute", "premultiplied", "pretrace_end",
    "pretrace_start", "prism", "prod", "projected_through", "pwr", "quadratic_spline", "quadric", "quartic",
    "quaternion", "quick_color", "quick_colour", "quilted", "radial", "radians", "radiosity", "radius",
    "rainbow", "ramp_wave", "rand", "range", "ratio", "reciprocal", "recursion_limit", "red", "reflection",
    "reflection_exponent", "refraction", "repeat", "rgb", "rgbf", "rgbft", "rgbt", "right", "ripples", "rotate",
    "roughness", "samples", "save_file", "scale", "scallop_wave", "scattering", "seed", "select", "shadowless",
    "sin", "sine_wave", "sinh", "sint16be", "sint16le", "sint32be", "sint32le", "sint8", "size", "sky",
    "sky_sphere", "slice", "slope", "slope_map", "smooth", "smooth_triangle", "solid", "sor", "spacing",
    "specular", "sphere", "sphere_sweep", "spherical", "spiral1", "spiral2", "spline", "split_union",
    "spotlight", "spotted", "sqr", "sqrt", "square", "srgb", "srgbf", "srgbft", "srgbt", "str", "strcmp",
    "strength", "strlen", "strlwr", "strupr", "sturm", "substr", "subsurface", "sum", "superellipsoid", "sys",
    "t", "tan", "tanh", "target", "text", "texture", "texture_list", "texture_map", "tga", "thickness",
    "threshold", "tiff", "tightness", "tile2", "tiles", "tiling", "tolerance", "toroidal", "torus", "trace",
    "transform", "translate", "translucency", "transmit", "triangle", "triangle_wave", "triangular", "true",
    "ttf", "turb_depth", "turbulence", "type", "u", "u_steps", "uint16be", "uint16le", "uint8",
    "ultra_wide_angle", "union", "up", "use_alpha", "use_color", "use_colour", "use_index", "utf8",
    "uv_indices", "uv_mapping", "uv_vectors", "v", "v_steps", "val", "variance", "vaxis_rotate", "vcross",
    "vdot", "version", "vertex_vectors", "vertical_angle", "vlength", "vnormalize", "vrotate", "vstr",
    "vturbulence", "warp", "water_level", "waves", "width", "wood", "wrinkles", "x", "y", "yes", "z",
});
// clang-format on

// clang-format off
constexpr std::array kDirectiveNames = std::to_array<std::string_view>({
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error", "fclose", "fopen", "for",
    "if", "ifdef", "ifndef", "include", "local", "macro", "range", "read", "render", "statistics", "switch",
    "undef", "version", "warning", "while", "write",
});
// clang-format on

}  // namespace

// Every reserved word starts with a lower-case letter, so that the test below can reject
// other names (POV-Ray's convention for user identifiers is a capital) without hashing them.
constexpr bool all_start_lower_case() {
  for (std::string_view w : kReservedWords)
    if (w.empty() || w[0] < 'a' || w[0] > 'z') return false;
  return true;
}
static_assert(all_start_lower_case());

namespace {

// A reserved word with its hash_name, so that a token's name_hash finds it without hashing.
struct HashedWord {
  std::string_view word;
  std::uint32_t hash;
  bool operator==(const HashedWord& o) const { return hash == o.hash && word == o.word; }
};
struct HashedWordHash {
  std::size_t operator()(const HashedWord& w) const noexcept { return w.hash; }
};

const std::unordered_set<HashedWord, HashedWordHash>& reserved_word_set() {
  static const std::unordered_set<HashedWord, HashedWordHash> words = [] {
    std::unordered_set<HashedWord, HashedWordHash> set;
    for (const std::string_view w : kReservedWords) set.insert(HashedWord{w, hash_name(w)});
    return set;
  }();
  return words;
}

}  // namespace

bool is_reserved_word(std::string_view word, std::uint32_t hash) {
  // Asked for every identifier the parser reads (158,000 times for the 1,000-sphere bench
  // scene): a hash lookup instead of a binary search over 450 names, and none at all for a
  // name that does not start with a lower-case letter (the loop variable I, Red, MyTexture).
  if (word.empty() || word[0] < 'a' || word[0] > 'z') return false;
  return reserved_word_set().contains(HashedWord{word, hash});
}

bool is_reserved_word(std::string_view word) {
  if (word.empty() || word[0] < 'a' || word[0] > 'z') return false;
  return is_reserved_word(word, hash_name(word));
}

std::span<const std::string_view> reserved_words() { return kReservedWords; }

bool is_directive_name(std::string_view word) {
  return std::find(kDirectiveNames.begin(), kDirectiveNames.end(), word) != kDirectiveNames.end();
}

}  // namespace solidray
