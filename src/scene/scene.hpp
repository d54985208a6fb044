#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "accel/embree_scene.hpp"
#include "core/huge_pages.hpp"
#include "core/source_loc.hpp"
#include "core/color.hpp"
#include "geometry/shape.hpp"
#include "scene/camera.hpp"
#include "scene/material.hpp"
#include "scene/scene_description.hpp"

namespace solidray {

// A light source ready to shade with: angles as cosines, axes normalised.
struct Light {
  Vec3 position;
  Color color{1.0};
  bool shadowless = false;  // a fill light: diffuse only, no shadow test, no highlights
  std::uint64_t light_group = 0;  // 0: lights every object lit by global lights (see reaches)
  bool media_interaction = true;   // scattering media scatter its light
  bool media_attenuation = false;  // atmospheric media dim its light on the way to surfaces
  LightKind kind = LightKind::point;
  Vec3 axis{0, 0, 1};  // spotlight, parallel, cylinder: unit direction from position to point_at
  Vec3 point_at{0, 0, 1};
  double cos_radius = std::cos(30.0 * 3.14159265358979323846 / 180);
  double cos_falloff = std::cos(45.0 * 3.14159265358979323846 / 180);
  double tightness = 0;
  // cylinder: the hotspot and outer radii of the beam around the axis line, in units.
  double beam_radius = 0, beam_falloff = 0;
  double fade_distance = 0;
  double fade_power = 0;
  // area_light: a grid of size1 × size2 lightlets spanning axis1 × axis2 around position.
  Vec3 area_axis1, area_axis2;
  int size1 = 1, size2 = 1;
  int adaptive = 100;
  bool jitter = false, circular = false, orient = false;
  // area_illumination on (only where is_area()): each lightlet lights the point from its own
  // direction and distance (Tracer::shade_with).
  bool area_illumination = false;
  bool photon_reflection = true, photon_refraction = true;  // its photons may bounce / refract
  // projected_through: the light reaches a point only along shadow rays that cross this
  // shape, which is in no acceleration structure and never drawn (null: none).
  std::shared_ptr<const Shape> projected_through;
  bool is_area() const { return size1 > 1 || size2 > 1; }
  // Whether the light falls on a shape: a group's light on the shapes inside that group, a
  // global one on the shapes in no group and those whose group has global_lights on.
  bool reaches(const ObjectAttributes& a) const {
    return light_group ? (a.light_groups & light_group) != 0 : a.global_lights;
  }
};
using PointLight = Light;

// A fog ready to apply (the formulas are in render/fog.hpp): `up` is a unit vector, the
// colour's filter tints what passes the fog and its transmit is the least that passes.
struct Fog {
  bool ground = false;  // fog_type 2
  double distance = 1;  // > 0
  ColorFT colour;
  Vec3 up{0, 1, 0};
  double offset = 0, alt = 0;
  // Stirs the fog (render/fog.hpp); inactive: none. POV-Ray's fog transformations do not
  // move its noise (checked: translate and scale leave its renders unchanged).
  Turbulence turbulence;
  double turb_depth = 0.5;
};

// A rainbow ready to apply (the formulas are in render/rainbow.hpp): unit vectors, its band
// and arc as angles in degrees.
struct Rainbow {
  Vec3 direction{0, 0, 1};  // the way the (virtual) sunlight travels
  double start = 0;         // the band's inner edge, angle − width/2 (index 0 there)
  double width = 1;         // > 0
  double distance = 1e7;    // > 0: tints what a ray meets at depth d by 1 − exp(−d/distance)
  double jitter = 0;
  Vec3 up{0, 1, 0};  // perpendicular to direction: where the arc is centred
  double half_arc = 180, half_falloff = 180;  // the arc, full within ±half_falloff
  ColorMap colours;
};

// How linear film values become the numbers in the file (POV-Ray 3.7's gamma rules).
struct OutputEncoding {
  // false: values are written as they are (scenes older than 3.7 without assumed_gamma).
  bool gamma_correct = true;
  double working_gamma = 1.0;  // assumed_gamma: the film value v stands for v^G
  // POV-Ray's File_Gamma: 0 for sRGB (its default), else the power-law gamma g the file is
  // encoded for (light L written as L^(1/g)). Set from the command line, not the scene.
  double file_gamma = 0.0;

  // A linear value in [0, 1] to the value written (sRGB-encoded v^G), before quantising.
  double encode(double v) const;
};

// A scene ready to render: shapes in an Embree scene, their materials, lights, camera.
struct Scene {
  Camera camera;
  std::vector<Light> lights;
  std::vector<std::unique_ptr<Shape>> shapes;
  // Shape::attributes.material indexes this. ~1.8 KB each, so 1,000 of them are better
  // written into huge pages (core/huge_pages.hpp).
  std::vector<Texture, HugePageAllocator<Texture>> materials;
  // The interior of each material's object (CSG children share their parent's): the
  // index into `interiors`, which also identifies the interior on a ray's ior stack.
  std::vector<std::uint32_t> material_interior;
  // The material shown where a ray meets a surface with this material from the inside
  // (interior_texture; Shape::seen_from_inside): its own index where the object has none.
  std::vector<std::uint32_t> material_inside;
  std::vector<Interior> interiors;
  // Per interior: whether its object is hollow (fog reaches rays inside it).
  std::vector<std::uint8_t> interior_hollow;
  // The interiors of the objects the camera is inside, outermost first: camera rays start
  // inside them (their media, their ior), as POV-Ray's do.
  std::vector<std::uint32_t> camera_interiors;
  // Where the first object is written whose part holding the camera is not hollow: POV-Ray
  // then shows no fog and no media (the builder drops them, with a warning there).
  std::optional<SourceLoc> camera_in_solid;
  bool any_transparent = false;  // some material can let light through
  // Some union holds a no_shadow part: its shadow rays walk its crossings past that part
  // (the part's shape has casts_shadow false, the union's has transmits_light).
  bool shadowless_parts = false;
  bool any_light_groups = false;  // some light belongs to a light_group (Light::reaches)
  bool any_projected_through = false;  // some light has projected_through (Light)
  bool uv_mapping = false;       // some material has a uv-mapped pattern (Shape::uv_point)
  // uv_mapping, or some shape has per-part materials (ObjectAttributes::part_materials):
  // shading then asks the shape for its uv or its part's materials.
  bool uv_or_part_materials = false;
  // Some material has an interior_texture (material_inside differs from it); sets
  // uv_or_part_materials too, so that only such scenes ask which side a ray sees.
  bool interior_textures = false;
  ColorFT background;
  // sky_sphere: its pigments, bottom layer first, each with the sky's transformations
  // composed after its own, evaluated at the unit direction of a ray that escapes (as a
  // point). Empty: such rays see `background`.
  std::vector<Pigment> sky;
  // Every fog, applied to each ray segment outside non-hollow objects; empty when the camera
  // is inside a non-hollow object (POV-Ray's fog then shows nowhere).
  std::vector<Fog> fogs;
  // Every rainbow (render/rainbow.hpp), on the same rays as the fogs and before them;
  // empty, as fogs, when the camera is inside a non-hollow object.
  std::vector<Rainbow> rainbows;
  // Some fog or rainbow: one test per ray for scenes without either.
  bool fog_or_rainbow = false;
  // Atmospheric media (render/media.hpp): along rays outside non-hollow objects, as fog.
  std::vector<Media> atmosphere;
  // Some ray can meet media: the atmosphere, or media in a hollow object's interior (media
  // of non-hollow objects never show, as in POV-Ray). False costs rays one test.
  bool any_media = false;
  // Some interior has dispersion (Interior::disperses): refraction splits white rays into
  // bands of the spectrum (render/dispersion.hpp). False costs refracted rays one test.
  bool any_dispersion = false;
  // Some light has media_attenuation on and there are atmospheric media or fogs to dim it.
  bool attenuating_lights = false;
  // any_transparent, any_media, attenuating_lights or shadowless_parts: a shadow ray that no opaque object
  // blocks may still be dimmed (one test for the shadow rays of scenes with none of them).
  bool filtered_shadows = false;
  Color ambient_light{1.0};
  Color irid_wavelength{0.70, 0.52, 0.48};  // global_settings { irid_wavelength C }
  int max_trace_level = 5;
  double adc_bailout = 1.0 / 255.0;
  // Radiosity's settings; absent: off, the ambient term is constant (render/radiosity.hpp).
  std::optional<RadiositySettings> radiosity;
  // Photons' settings; absent: no photons are shot (render/photon_shooting.hpp).
  std::optional<PhotonSettings> photons;
  // mm_per_unit and subsurface { samples … } (render/subsurface.hpp); any_subsurface: some
  // finish has a subsurface block (one test on the shading path of scenes with none).
  SubsurfaceSettings subsurface;
  bool any_subsurface = false;
  // Plain shading (Tracer::shade_with's kPlain instantiation): plain_lighting, no light in a
  // light_group or with area_illumination and a bailout of at least 0; plain_materials[m],
  // material m has a single texture with no layered finishes, no reflection, no
  // iridescence and no subsurface light. A ray that meets a plain material in a plain-lit
  // scene (without radiosity or photons) is shaded by code with those features compiled out.
  // plain_materials[m] is plain_simple where the finish also has no crand, no metallic and
  // brilliance 1; in a scene whose lights are all point lights (point_lights_only: no
  // spotlight, cylinder or parallel light, no fade, no area grid, no projected_through)
  // such a material takes the kSimple instantiation, which compiles those out too.
  // All are set at the end of build_scene; a scene built by hand leaves them off.
  static constexpr std::uint8_t plain = 1, plain_simple = 2;
  bool plain_lighting = false;
  bool point_lights_only = false;
  std::vector<std::uint8_t> plain_materials;  // 0, plain or plain_simple
  // The objects photons are shot at: the world bounding sphere of each object with
  // photons { target }, and its spacing multiplier, in the order the builder finishes them
  // (a CSG target after the targets inside it). Each target object has an id, numbered in
  // the order the builder enters them (so the targets inside one have the ids after its
  // own): the shapes that are part of it carry ObjectAttributes::photon_target in
  // [first_id, last_id].
  struct PhotonTarget {
    Vec3 centre;
    double radius;
    double spacing_multiplier;
    std::uint32_t first_id = 0;
    std::uint32_t last_id = 0;
  };
  std::uint32_t photon_target_ids = 0;  // how many target objects were numbered
  std::vector<PhotonTarget> photon_targets;
  double language_version = 3.7;
  OutputEncoding encoding;
  std::unique_ptr<EmbreeScene> accel;
  int finite_objects = 0;
  int infinite_objects = 0;
  std::vector<std::string> warnings;  // from parsing and building, formatted
};

// Validates a description and builds the scene from it. Throws InputError for a description
// that cannot be built (a sphere with a negative radius, a degenerate camera).
Scene build_scene(const SceneDescription& desc);

// The shape of one object as build_scene places it at the top level (its materials are
// made and dropped): what the scene language's trace(), inside(), min_extent() and
// max_extent() ask about while the scene is still being parsed. Throws InputError as
// build_scene does.
std::unique_ptr<Shape> build_object_shape(const ObjectDesc& object);

}  // namespace solidray
