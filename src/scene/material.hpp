#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/color.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "scene/color_map.hpp"
#include "scene/pattern.hpp"
#include "scene/slope_map.hpp"

namespace solidray {

// POV-Ray's `finish { … }` with its 3.7 defaults (see research/povray.md §2).
struct Finish {
  Color ambient{0.1};
  Color emission{0.0};
  double diffuse = 0.6;
  // `diffuse Front, Back`: the share of the light from lights on the surface's other side
  // (thin translucent things: leaves, paper, lamp shades). As in POV-Ray 3.7 (measured):
  // Back·(−n·l)^brilliance·pigment, no highlights, the shadow ray tested from the point to
  // the light (a thin box shadows its own far face); not added where double_illuminate
  // already lights the surface from behind. 0: off (a `diffuse` without ", Back" resets it).
  double diffuse_back = 0.0;
  double brilliance = 1.0;
  double phong = 0.0;
  double phong_size = 40.0;
  double specular = 0.0;
  double roughness = 0.05;
  // Highlights tinted by the pigment (0: the light's colour, 1: the pigment's).
  double metallic = 0.0;
  // reflection: the share of the mirror ray added, from reflection_min at normal incidence
  // to reflection_max at grazing incidence (by (1 − cos θ)^falloff, or by Fresnel).
  Color reflection_min{0.0};
  Color reflection_max{0.0};
  bool reflection_fresnel = false;
  double reflection_falloff = 1.0;
  double reflection_exponent = 1.0;
  double reflection_metallic = 0.0;
  // conserve_energy: the reflected share is taken from the light the surface lets through
  // (filter and transmit scaled by 1 − reflection, per channel, at the ray's angle). As in
  // POV-Ray 3.7 (checked against its renders), the diffuse part is not dimmed.
  bool conserve_energy = false;
  // crand: grain, the diffuse light of each light darkened by up to crand, varying from point
  // to point (POV-Ray draws it at random; solidray from a hash of the point and the light,
  // so renders are reproducible and do not depend on threads).
  double crand = 0.0;
  // irid { amount thickness T turbulence U }: thin-film iridescence (render/iridescence.hpp).
  // Each light's contribution (diffuse and highlights) is scaled per channel by
  // 1 + amount·cos(2π·T'·(cos θ_light + cos θ_eye)/λ), λ the scene's irid_wavelength.
  // 0: off.
  double irid = 0.0;
  double irid_thickness = 0.0;
  double irid_turbulence = 0.0;
  // subsurface { translucency C anisotropy G }: POV-Ray 3.7's subsurface light transport,
  // translucency in mm (global mm_per_unit gives the scene's scale), G the mean cosine of
  // the scattering. Drawn by its diffusion term (render/subsurface.hpp), replacing the diffuse term.
  bool subsurface = false;
  Color translucency{0.0};
  Color anisotropy{0.0};
  bool reflects() const { return max_component(reflection_min) > 0 || max_component(reflection_max) > 0; }
  bool operator==(const Finish&) const = default;
};

struct Media;

// POV-Ray's `interior { … }`: what is inside an object's surface.
struct Interior {
  double ior = 1.0;
  double fade_distance = 0.0;
  double fade_power = 0.0;
  Color fade_color{0.0};
  // `caustics C`: POV-Ray's faked caustics. A shadow ray crossing this object's surface
  // passes 1 + |cos θ|^(45·C) times the light, θ between the ray and the (perturbed)
  // normal (render/shading.cpp, transmitted_light). 0: off.
  double caustics = 0.0;
  // `dispersion D dispersion_samples N`: refracted light split into N bands of the spectrum
  // whose extreme violet and red iors have the ratio D (render/dispersion.hpp). 1: none.
  double dispersion = 1.0;
  int dispersion_samples = 7;
  bool disperses() const { return dispersion != 1.0; }
  // The media inside (scene/media.hpp), in the order written; their effects add. Shared:
  // interiors are copied with every object that inherits one.
  std::vector<std::shared_ptr<const Media>> media;
  bool operator==(const Interior&) const = default;
};

struct Pigment;

// `pigment_map { [v0 P0] [v1 P1] … }`: whole pigments at pattern values, blended like the
// colours of a colour map (sorted by value; the first below, the last above the range).
struct PigmentMap {
  std::vector<double> values;
  std::vector<Pigment> pigments;
  bool empty() const { return values.empty(); }
};

// A pigment: a pattern over space mapped to colours. The pattern (its kind, parameters,
// transform, turbulence and wave) is the base; what it maps to is one of
//  - solid: colors[0];
//  - a list pattern (checker, hexagon, brick): entry `index` of list_pigments when those are
//    given (`checker pigment {…} pigment {…}`), else of colors;
//  - a value pattern: pigment_map when given, else color_map, else the pattern's default map;
//  - image_map: the image's colour at the point in pattern space.
struct Pigment : Pattern {
  // POV-Ray's default pigment is black; its default checker colours are blue then green.
  std::vector<ColorFT> colors{ColorFT{}};
  std::vector<Pigment> list_pigments;
  ColorMap color_map;
  PigmentMap pigment_map;

  // `normal`: the unit shading normal there, for slope patterns (zero where none is known).
  ColorFT at(const Vec3& world_point, const Vec3& normal = Vec3(0, 0, 0)) const;
  // Whether some point of the pigment lets light through (filter or transmit above 0).
  bool can_transmit() const;
  // Moves the pigment and every pigment inside it (a transformation written after it).
  void transform(const Transform& t);
};


// The colour map POV-Ray uses for a pattern given none: a grey ramp from black to white for
// most, a pattern's own for bozo, marble, wood and agate.
const ColorMap& default_color_map(PatternKind kind);
// The same for a pattern as written: `mandel` (not julia or magnet) has its own map too.
const ColorMap& default_color_map(const Pattern& pattern);

// `normal { PATTERN [amount] … }`: perturbs the shading normal by the slope of a pattern.
//  - bumps, dents, wrinkles and any other value pattern (gradient, onion, …): the normal is
//    tilted against the gradient of the pattern's value, taken numerically in pattern space
//    (four tetrahedral samples, as POV-Ray does for patterns without a formula of their own);
//  - ripples and waves: POV-Ray's formulas, waves of sin(2π(d·frequency + phase)) around its
//    measured sources (wave_sources.hpp), each tilting the normal along the direction from it.
// The amount is `bump_size` or the float after the pattern; 0 (or no pattern) leaves the
// normal alone.
//  - `normal_map { [v0 N0] [v1 N1] … }` after a value pattern: whole normals at pattern values
//    (map_values sorted, map_normals beside them). As POV-Ray does, the two entries around
//    the pattern value each perturb the normal, and the two results are blended linearly by
//    the value's place between theirs and normalised; below the first value the first entry
//    decides alone, at or above the last the last. The outer amount is then unused.
//  - `checker normal {A} normal {B}` (hexagon: three, brick: two): the list pattern selects
//    the entry that perturbs; map_values is then empty.
//  - `slope_map { [v <h, s>] … }` after a value pattern: the value becomes a height (and
//    slope) through the map before it is differentiated (slope_map.hpp).
//  - `bump_map { … }` (kind image_map): the image's brightness, or palette index, as a height
//    field across the image (bump_map.hpp); the amount is its bump_size.
struct Normal : Pattern {
  double amount = 0;
  // `accuracy`: the step of the numerical slope, in pattern units (POV-Ray's default 0.02).
  double accuracy = 0.02;
  std::vector<double> map_values;
  std::vector<Normal> map_normals;
  SlopeMap slope_map;           // empty: the value is the height
  bool bump_use_index = false;  // bump_map: a palette image's indices as heights
  bool mapped() const { return !map_normals.empty(); }
  bool active() const { return mapped() || (kind != PatternKind::solid && amount != 0); }
  // The perturbed unit normal at a world point; `n` is the unit geometric normal.
  Vec3 perturb(const Vec3& n, const Vec3& world_point) const;
  // Moves the normal as a whole: its pattern and every normal_map entry.
  void transform(const Transform& t);
};

// A texture. A `texture_map` or list pattern of textures (`texture { gradient y texture_map
// { [0 T0] [1 T1] } }`, `texture { checker texture {A} texture {B} }`) keeps its pattern in
// map_pattern and its entries in map_textures; POV-Ray then lights each of the (at most two)
// entries around the pattern value with its own pigment, finish and normal and blends the
// results by the pattern's weights (see blend_at). `pigment` of a mapped texture is the
// same blend of the entries' pigments (a pigment_map or list pigment), what shadow rays,
// the albedo output and the transparency checks see.
// `average texture_map { [w T] … }`: map_pattern.kind is average and map_values hold the
// weights in the order written; the renderer lights every entry and weighs the colours,
// and `pigment` is the average of the entries' pigments.
struct Texture {
  Pigment pigment;
  Finish finish;
  Normal normal;
  Pattern map_pattern;             // kind solid while not mapped
  std::vector<double> map_values;  // a value pattern's entry values, sorted; empty for a list
  std::vector<Texture> map_textures;
  // A layered texture's layers below the top one, bottom first, each with its own finish
  // (add_texture_layer); `finish` is then the top layer's — the one a later `finish {…}`
  // changes, as in POV-Ray. Empty for one layer, and emptied by settle_layer_finishes
  // where every layer would be lit alike.
  std::vector<Finish> lower_finishes;
  // The same layers' normals, bottom first, always as many as lower_finishes: POV-Ray lights
  // each layer with its own normal, the unperturbed one where the layer has none (not the
  // layer's below or above), and `normal` is then the top layer's.
  std::vector<Normal> lower_normals;

  bool mapped() const { return !map_textures.empty(); }
  // The entries to light at a world point: `first` with weight 1 − t and `second` with t
  // (t = 0 and second = first where one entry decides: a list pattern, or a value at or
  // beyond the map's ends). Neighbouring entries blend linearly, as colours in a colour map.
  struct Blend {
    const Texture* first;
    const Texture* second;
    double t;
  };
  Blend blend_at(const Vec3& world_point, const Vec3& normal = Vec3(0, 0, 0)) const;
  // Sets `pigment` to the pattern's blend of the entries' pigments (after the entries or
  // map_pattern change).
  void update_blended_pigment();
  // Moves the texture as a whole: its pigment, normal, pattern and every entry.
  void transform(const Transform& t);
  // transform() for a transformation of the object that holds the texture: uv-mapped
  // patterns stay where they are (their uv lives on the surface, in object space).
  void move_with_object(const Transform& t);
};

// `texture { uv_mapping … }`: the texture's pigment, normal and pattern, and every entry's,
// are uv-mapped.
void set_uv_mapping(Texture& texture);
// Whether any pattern of the texture (or of an entry) is uv-mapped: shading then asks the
// shape for its uv.
bool uses_uv_mapping(const Texture& texture);

// A layered texture (`texture { A } texture { B } …`, B on top of A) as one texture: its
// pigment becomes `layered`, whose list_pigments are the layers from the bottom up, and the
// finishes below the top one go to lower_finishes. POV-Ray lights each layer with its own
// finish and adds them, each weighted by the filter/transmit colour Tᵢ = Πⱼ₍above i₎(rgbⱼ fⱼ
// + tⱼ) of the layers above it. The ambient and diffuse light are linear in the surface
// colour, so the layers composite into one pigment colour Σᵢ rgbᵢ·(1 − fᵢ − tᵢ)·Tᵢ, lit with
// the top finish — exactly POV-Ray's sum when the bottom layer is opaque and the finishes
// agree; the renderer adds what a lower layer's own finish and normal change (shading.cpp).
// `normal` becomes the top layer's (the one a later `normal {…}` changes, and the one the
// refracted ray bends by), the lower layers' go to lower_normals; a composite that still
// lets light through is approximated with a scalar filter.
void add_texture_layer(Texture& base, const Texture& layer);
// Empties lower_finishes (and lower_normals) where the layers' own finishes and normals
// change nothing: no layer has a normal pattern, no lower layer has highlights or
// reflection, and all agree with the top in ambient, emission, diffuse and brilliance (the
// composite pigment lit with the top finish and normal is then exact). Also where the
// pigment is no longer the layered stack (a later `pigment {…}` replaced it). Recurses
// into texture_map entries.
void settle_layer_finishes(Texture& texture);

// material { texture {…} interior_texture {…} interior {…} }: any part may be absent (the
// object keeps its own).
struct Material {
  std::optional<Texture> texture;
  std::optional<Texture> interior_texture;
  std::optional<Interior> interior;
};

}  // namespace solidray
