#pragma once

// The scene description: plain data produced by the parser/evaluator and consumed by the
// builder. Nothing here knows about Embree or rendering; a test can construct one by hand.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/color.hpp"
#include "core/source_loc.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "geometry/blob.hpp"
#include "geometry/isosurface.hpp"
#include "geometry/julia_fractal.hpp"
#include "geometry/lathe.hpp"
#include "geometry/height_field.hpp"
#include "geometry/polygon.hpp"
#include "geometry/prism.hpp"
#include "geometry/lemon.hpp"
#include "geometry/ovus.hpp"
#include "geometry/sor.hpp"
#include "geometry/sphere_sweep.hpp"
#include "geometry/text.hpp"
#include "geometry/mesh.hpp"
#include "geometry/nurbs_patch.hpp"
#include "geometry/parametric.hpp"
#include "scene/copy_on_write.hpp"
#include "scene/material.hpp"
#include "scene/photon_settings.hpp"
#include "scene/radiosity_settings.hpp"
#include "scene/subsurface_settings.hpp"
#include "scene/media.hpp"

namespace solidray {

struct SphereDesc {
  Vec3 centre;
  double radius = 1;
};

// plane { <normal>, distance }: the surface normal·p = distance; the solid is the half-space
// normal·p < distance. `normal` as written (the builder normalises, as POV-Ray does).
struct PlaneDesc {
  Vec3 normal{0, 1, 0};
  double distance = 0;
};

// box { <corner1>, <corner2> }: any two opposite corners.
struct BoxDesc {
  Vec3 corner1{-1, -1, -1};
  Vec3 corner2{1, 1, 1};
};

// cylinder { <base>, <cap>, radius [open] }
struct CylinderDesc {
  Vec3 base{0, 0, 0};
  Vec3 cap{0, 1, 0};
  double radius = 1;
  bool open = false;
};

// cone { <base>, base_radius, <cap>, cap_radius [open] }
struct ConeDesc {
  Vec3 base{0, 0, 0};
  double base_radius = 1;
  Vec3 cap{0, 1, 0};
  double cap_radius = 0;
  bool open = false;
};

// disc { <centre>, <normal>, radius [, hole_radius] }: a flat surface, not a solid.
struct DiscDesc {
  Vec3 centre{0, 0, 0};
  Vec3 normal{0, 1, 0};
  double radius = 1;
  double hole_radius = 0;
};

// A general quadric xᵀQx = 0 with x = (x, y, z, 1) and Q symmetric (row-major 4×4); the
// solid is xᵀQx ≤ 0. POV-Ray's quadric { <A,B,C>, <D,E,F>, <G,H,I>, J } and solidray's
// extension quadric { matrix <16 numbers> } both become this form.
struct QuadricDesc {
  std::array<double, 16> q{};
};

// torus { major, minor [sturm] }: in the x-z plane around the y axis.
struct TorusDesc {
  double major = 1;
  double minor = 0.25;
  bool sturm = false;
};

// superellipsoid { <e, n> }: in the cube [−1, 1]³ (geometry/superellipsoid.hpp).
struct SuperellipsoidDesc {
  double e = 1, n = 1;
};

// lathe { [linear_spline | cubic_spline | bezier_spline] n, <r, y>, … [sturm] }: the
// profile's segments, r as u and y as v (geometry/lathe.hpp).
struct LatheDesc {
  std::vector<PlaneCurve> segments;
};

// prism { [linear_spline | bezier_spline] [linear_sweep | conic_sweep] h1, h2, n, <x, z>, …
// [open] [sturm] }: the curves' segments (geometry/prism.hpp).
struct PrismDesc {
  std::vector<Prism::Segment> segments;
  double height1 = 0, height2 = 1;
  bool conic = false;
  bool open = false;
};

// text { ttf "font.ttf" "string" thickness, offset }: the glyphs laid out along x, in
// units of the font's em (geometry/text.hpp).
struct TextDesc {
  std::vector<Text::Glyph> glyphs;
  double thickness = 1;
};

// sor { n, <r, y>, … [open] [sturm] }: the points as written (geometry/sor.hpp).
struct SorDesc {
  std::vector<Sor::Point> points;
  bool open = false;
  bool sturm = false;
};

// ovus { bottom_radius, top_radius } (geometry/ovus.hpp).
struct OvusDesc {
  double bottom_radius = 1, top_radius = 0.5;
};

// lemon { <base>, base_radius, <cap>, cap_radius, inner_radius [open] } (geometry/lemon.hpp).
struct LemonDesc {
  Vec3 base{0, 0, 0}, cap{0, 1, 0};
  double base_radius = 0, cap_radius = 0, inner_radius = 1;
  bool open = false;
};

// sphere_sweep { linear_spline | b_spline | cubic_spline N, <c>, r, … [tolerance T] }: the
// spheres as written (geometry/sphere_sweep.hpp); the tolerance is kept, unused.
struct SphereSweepDesc {
  SphereSweep::Kind kind = SphereSweep::Kind::linear_spline;
  std::vector<SphereSweep::Sphere> spheres;
  double tolerance = 1e-6;
};

// blob { [threshold T] sphere { C, R, [strength] S … } cylinder { A, B, R, [strength] S … }
// component S, R, C … [sturm] [hierarchy] }: the components in blob space (geometry/blob.hpp).
struct BlobDesc {
  std::vector<Blob::Component> components;
  // Each component's own texture (pigment, finish, normal or texture in its block), in blob
  // space, moved by the component's transformations written after it; none (or beyond the
  // vector's end, which is empty when no component has one): the blob's.
  std::vector<std::optional<Texture>> textures;
  double threshold = 1;
  bool sturm = false;
};

// isosurface { function { … } [contained_by { box | sphere }] [threshold] [accuracy]
// [max_gradient] [open] … }: the compiled function and the settings (geometry/isosurface.hpp).
struct IsosurfaceDesc {
  Isosurface::Settings settings;
};

// parametric { function {…} ×3 <u1, v1>, <u2, v2> [contained_by { box | sphere }]
// [max_gradient] [accuracy] [precompute …] … }: the compiled functions and the settings
// (geometry/parametric.hpp). Held by pointer in the variant (it is larger than a triangle).
struct ParametricDesc {
  Parametric::Settings settings;
};

// julia_fractal { <p> … }: the fractal's settings (geometry/julia_fractal.hpp).
struct JuliaFractalDesc {
  JuliaFractal::Settings settings;
};

// poly { N, <coefficients> [sturm] }, cubic { <20> }, quartic { <35> } and
// polynomial { N, xyz(i,j,k):c … }: coefficients in POV-Ray's order (geometry/poly.hpp).
struct PolyDesc {
  int order = 2;
  std::vector<double> coefficients;
  bool sturm = false;
};

// polygon { n, <p1>, …, <pn> }: the outlines (each without its repeated closing point), in
// object space (geometry/polygon.hpp).
struct PolygonDesc {
  std::vector<std::vector<Vec3>> loops;
};

// height_field { png "file" [smooth] [water_level F] … }: the samples, shared by the objects
// made from one declared height field (geometry/height_field.hpp).
struct HeightFieldDesc {
  std::shared_ptr<const HeightFieldData> data;
};

// triangle { a, b, c } and smooth_triangle { a, na, b, nb, c, nc }: open surfaces.
struct TriangleDesc {
  Vec3 a, b, c;
  bool smooth = false;
  Vec3 na, nb, nc;  // smooth only
  // A flat triangle's outside as POV-Ray keeps it (where its texture shows, its
  // interior_texture on the other side), in the space world_from_object maps into: zero
  // until a transformation is written on it, meaning −(b − a) × (c − a); each transformation
  // then sets it by pov_triangle_outside_after() (geometry/triangle.hpp).
  Vec3 outside;
};

// mesh { … }, mesh2 { … } and obj_mesh { "file.obj" }: the finished buffers (geometry/mesh.hpp),
// shared by every copy of the description, so that a mesh declared once and used many
// times is one buffer (and one Embree scene, instanced).
struct MeshDesc {
  std::shared_ptr<const MeshData> data;
  std::size_t degenerate = 0;  // triangles dropped by MeshData::finish()
  // The textures MeshData::texture_indices index (a mesh2's texture_list, the textures of a
  // mesh's single triangles), in the mesh's object space; null without them.
  std::shared_ptr<const std::vector<Texture>> textures;
};

// bicubic_patch { type … <P1> … <P16> }: 16 control points, row by row. POV-Ray's
// tessellation settings are kept as written (solidray intersects the patch exactly).
struct BicubicPatchDesc {
  std::array<Vec3, 16> points{};
  int type = 0;
  double flatness = 0;
  int u_steps = 0, v_steps = 0;
  // uv_vectors: the uv of the corners (u, v) = (0, 0), (1, 0), (1, 1), (0, 1), for uv_mapping.
  std::array<Vec3, 4> uv_corners{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
};

// nurbs_patch { … } (a solidray extension): the surface as written, already checked
// (geometry/nurbs_patch.hpp's nurbs_problem finds nothing wrong with it).
struct NurbsPatchDesc {
  NurbsSurface surface;
};

struct ObjectDesc;
struct LightDesc;

// union / merge / intersection / difference { children }. The children's transforms and
// textures are relative to the CSG object's own space. Copies of the object share the
// children until one of them changes them (a declared CSG used many times).
struct CsgDesc {
  enum class Kind { union_, merge, intersection, difference };
  Kind kind = Kind::union_;
  CopyOnWriteVector<ObjectDesc> children;
  // The light sources written in the block (or in CSG children, hoisted here), in the CSG's
  // own space: they move with every transformation of the object, and each copy of it that
  // reaches the scene adds its own (POV-Ray's lights "attached" to an object). They take no
  // part in the CSG's solid.
  CopyOnWriteVector<LightDesc> lights;
  // A light_group: its lights light only the objects inside it (and, with global_lights,
  // the group's objects are lit by the lights outside every group too).
  bool light_group = false;
  bool global_lights = false;
  // split_union (a union's, on by default): POV-Ray's automatic bounding takes such a union
  // apart into its children, so in a scene of two objects or more its bounded_by does
  // nothing (when no child is infinite).
  bool split_union = true;
};

// A variant is as large as its largest alternative and every object carries one, so the
// rare large patch (408 bytes) is held by pointer: the variant is then 160 bytes (a
// triangle's), not 416.
using PrimitiveDesc =
    std::variant<SphereDesc, PlaneDesc, BoxDesc, CylinderDesc, ConeDesc, DiscDesc, QuadricDesc, TorusDesc,
                 SuperellipsoidDesc, IsosurfaceDesc, JuliaFractalDesc, BlobDesc, SorDesc, SphereSweepDesc, OvusDesc, LemonDesc, PrismDesc, LatheDesc, TextDesc, PolyDesc, PolygonDesc, HeightFieldDesc,
                 TriangleDesc, MeshDesc, CopyOnWrite<BicubicPatchDesc>, CopyOnWrite<ParametricDesc>, NurbsPatchDesc, CsgDesc>;

// An object as written. Its transform and texture are relative to its parent's space (the
// world for a top-level object). The texture already includes the transforms written after
// it in the object; a child without a texture inherits its nearest textured ancestor's.
struct ObjectDesc {
  PrimitiveDesc primitive;
  Transform world_from_object;
  // The light groups whose lights reach the object (bit k: group k + 1; set on every object
  // inside a light_group, nested groups adding theirs), and whether the lights outside every
  // group do: always for an object in no group, else only if every group around it has
  // global_lights on.
  std::uint64_t light_groups = 0;
  bool global_lights = true;
  // Absent: the object has no texture of its own and gets the default one (black pigment,
  // default finish) — or, inside CSG, its parent's. Shared by the copies of the object
  // until one of them changes it (a Texture is ~1.8 KB; copy_on_write.hpp).
  CopyOnWrite<Texture> texture;
  // interior_texture { … }: the texture where a ray meets the surface from its inside (see
  // Shape::seen_from_inside). Absent: the parent's (inherited on its own, as the texture
  // is), else the texture shows on both sides.
  CopyOnWrite<Texture> interior_texture;
  // Absent: the parent's interior (a CSG's children share it), else the default (ior 1).
  std::optional<Interior> interior;
  bool no_shadow = false;
  // Rays that do not see the object (ObjectAttributes::hidden_from): 1 `no_image`, 2
  // `no_reflection`. Drawn for whole objects; on a part of a CSG object, warned and ignored.
  std::uint8_t hidden_from = 0;
  // no_radiosity: radiosity's gathering rays do not see it (nor its CSG children).
  bool no_radiosity = false;
  // photons { … }: absent, the parent's (a CSG's children take its block), else the defaults
  // (collect on, no target, no bounces; pass_through where no_shadow).
  std::optional<ObjectPhotons> photons;
  // double_illuminate: lit by the lights on both sides of its surface (its CSG children too).
  bool double_illuminate = false;
  bool inverse = false;
  // Some transformation was written on the object (even an identity: POV-Ray's lone
  // triangles inside it change their outside then; TriangleDesc::outside).
  bool transformed = false;
  // hollow: fog reaches the inside of the object (a ray inside a non-hollow object sees no
  // fog, as in POV-Ray). A CSG's children inherit it.
  bool hollow = false;
  // clipped_by { … }: only the parts of this object's surface inside all of these remain.
  std::vector<ObjectDesc> clipped_by;
  // bounded_by { … }: as read. The builder keeps it only on the objects POV-Ray 3.7 keeps it
  // on (CSG, text, poly/cubic/quartic), where a ray that misses a bound misses the object.
  std::vector<ObjectDesc> bounded_by;
  SourceLoc loc;
};

enum class LightKind { point, spotlight, parallel, cylinder };

// area_light <axis1>, <axis2>, size1, size2 [adaptive a] [jitter] [circular] [orient]
struct AreaLightDesc {
  Vec3 axis1{1, 0, 0};
  Vec3 axis2{0, 0, 1};
  int size1 = 1;
  int size2 = 1;
  int adaptive = 100;  // POV-Ray's default: without `adaptive` the whole grid is sampled
  bool jitter = false;
  bool circular = false;
  bool orient = false;
  bool written = false;  // area_light itself was written, not only these flags
};

struct LightDesc {
  Vec3 position;
  Color color{1.0};
  bool shadowless = false;
  std::uint64_t light_group = 0;  // its light_group's bit (ObjectDesc::light_groups), 0: global
  SourceLoc loc;
  LightKind kind = LightKind::point;
  Vec3 point_at{0, 0, 1};  // spotlight and parallel: the axis points from position to here
  double radius = 30;      // spotlight hotspot half-angle, degrees; cylinder: hotspot radius
  double falloff = 45;     // spotlight outer half-angle, degrees; cylinder: outer radius
  double tightness = 0;
  double fade_distance = 0;
  double fade_power = 0;
  // media_interaction: scattering media scatter this light (POV-Ray's default: on);
  // media_attenuation: atmospheric media dim its light on the way to surfaces (default: off).
  bool media_interaction = true, media_attenuation = false;
  // photons { reflection … refraction … }: whether its photons may bounce off and pass
  // through targets (POV-Ray's lights shoot both kinds unless told otherwise).
  bool photon_reflection = true, photon_refraction = true;
  std::optional<AreaLightDesc> area;
  // area_illumination on: an area light's diffuse and highlights come from each lightlet's
  // direction and distance, not from its centre (render/shading.cpp). No effect without an
  // area light.
  bool area_illumination = false;
  // looks_like { object }: the light's visible shape, already moved to the light (and by the
  // light's later transformations). Added to the scene as an object that casts no shadow.
  // Zero or one element (a vector because ObjectDesc is large and often absent).
  std::vector<ObjectDesc> looks_like;
  // projected_through { object }: the light reaches a point only along a shadow ray that
  // crosses this object (render/shading.cpp); never drawn. Zero or one element, as above.
  std::vector<ObjectDesc> projected_through;
};

// mesh_camera { rays_per_pixel distribution [max_distance] mesh { … }… [smooth] } as written
// and checked by the parser (scene/mesh_camera.hpp has what it draws): its meshes' buffers,
// each with its transformation into the world.
struct MeshCameraDesc {
  struct Mesh {
    std::shared_ptr<const MeshData> data;
    Transform world_from_object;
  };
  int rays_per_pixel = 1;
  int distribution = 0;
  double max_distance = 0;
  bool smooth = false;
  std::vector<Mesh> meshes;
};

// POV-Ray's camera as written (its defaults); the builder converts it to eye, view direction,
// up and right following POV-Ray's fixed modifier order. See research/povray.md §1.
struct CameraDesc {
  Vec3 location{0, 0, 0};
  Vec3 direction{0, 0, 1};
  Vec3 up{0, 1, 0};
  Vec3 right{1.33, 0, 0};
  Vec3 sky{0, 1, 0};
  std::optional<Vec3> look_at;
  std::optional<double> angle;           // horizontal field of view in degrees, across `right`
  std::optional<double> vertical_angle;  // extension: vertical field of view in degrees, across `up`
  std::optional<double> angle2;          // `angle H, V`: a spherical camera's vertical angle
  Transform transform;                   // translate/rotate/scale/matrix inside the camera block
  // Whether `right` / `up` were written: an orthographic camera given neither takes its view
  // size from the distance to look_at (research/povray.md §1).
  bool had_right = false, had_up = false;
  bool orthographic = false;  // parallel rays; else perspective (or `type`)
  // A projection other than perspective and orthographic: "spherical", "fisheye",
  // "ultra_wide_angle", "panoramic", "cylinder" (with cylinder_type 1–4), "omnimax" or
  // "mesh_camera" (with mesh_camera).
  std::optional<std::string> type;
  int cylinder_type = 0;
  std::shared_ptr<const MeshCameraDesc> mesh_camera;
  // Focal blur (POV-Ray 3.7): `aperture A`, `blur_samples [Min,] Max`, `focal_point P`,
  // `confidence C`, `variance V`, as written (the builder checks and converts them; see
  // scene/camera.hpp). No blur unless both the aperture and blur_samples are given.
  double aperture = 0;
  int blur_samples_max = 0;             // 0: not written
  std::optional<int> blur_samples_min;  // default 4 if Max < 7, else 7 (at most Max)
  Vec3 focal_point{0, 0, 0};
  double confidence = 0.9, variance = 1.0 / 128;
  // `normal { … }`: perturbs every camera ray (scene/camera.hpp); empty when not written.
  std::optional<Normal> normal;
  // `bokeh { pigment {…} }`: focal blur's lens shape (scene/focal_blur.hpp); empty: the disc.
  std::optional<Pigment> bokeh;
  SourceLoc bokeh_loc;
  SourceLoc loc;
};

// sky_sphere { pigment {…} [pigment {…}]… [transformations] }: the colour of rays that leave
// the scene, from the pigments evaluated at the ray's unit direction (a point on the unit
// sphere around the origin). The first pigment is the bottom layer, as in a layered texture.
// The sky's transformations move all of its pigments, wherever they are written.
struct SkySphereDesc {
  std::vector<Pigment> pigments;
  Transform world_from_sky;
  SourceLoc loc;
};

// fog { [fog_type 1|2] distance D colour C [turbulence V] [turb_depth F] [omega F] [lambda F]
// [octaves N] [fog_offset F] [fog_alt F] [up V] [transformations] }, with POV-Ray's defaults.
// distance 0 (the default) is POV-Ray's "fog off". The transformations turn `up` (only their
// linear part: translations do not move it) and nothing else.
struct FogDesc {
  int type = 1;  // 1: constant density, 2: ground fog (dense below fog_offset along up)
  double distance = 0;
  ColorFT colour;         // filter tints what the fog lets through, transmit is the least it lets through
  Turbulence turbulence;  // octaves, omega and lambda with the pattern defaults (6, 0.5, 2)
  double turb_depth = 0.5;
  double offset = 0, alt = 0;
  Vec3 up{0, 1, 0};
  Transform world_from_fog;
  SourceLoc loc;
};

// rainbow { … }: a fog-like arc of colours around the direction the (virtual) sunlight
// travels (render/rainbow.hpp has the formulas). Angles in degrees, as written.
struct RainbowDesc {
  Vec3 direction{0, 0, 0};  // required (POV-Ray: "direction vector is zero")
  double angle = 0, width = 0;
  double distance = 1e7;  // POV-Ray's default: far enough not to tint objects
  double jitter = 0;
  Vec3 up{0, 1, 0};
  double arc_angle = 360, falloff_angle = 360;
  ColorMap colours;
  SourceLoc loc;
};

// The scene's top-level objects, reserved large by the parser (see Parser::parse).
using ObjectList = std::vector<ObjectDesc>;

struct SceneDescription {
  std::optional<CameraDesc> camera;  // absent: POV-Ray's default camera
  std::optional<SkySphereDesc> sky_sphere;
  std::vector<FogDesc> fogs;  // all apply, in order
  std::vector<RainbowDesc> rainbows;
  std::vector<Media> media;   // atmospheric media (scene-level `media { … }`); their effects add
  std::vector<LightDesc> lights;
  ObjectList objects;
  // Default: clear black, POV-Ray 3.7's rgbt <0, 0, 0, 1> (only alpha output sees the transmit).
  ColorFT background{Color(0.0), 0.0, 1.0};
  std::optional<double> assumed_gamma;
  Color ambient_light{1.0};
  // global_settings { irid_wavelength C }: the wavelengths of iridescence's three channels
  // (POV-Ray 3.7's default).
  Color irid_wavelength{0.70, 0.52, 0.48};
  int max_trace_level = 5;
  double adc_bailout = 1.0 / 255.0;
  // global_settings { radiosity { … } }: absent, radiosity is off.
  std::optional<RadiositySettings> radiosity;
  // global_settings { mm_per_unit …  subsurface { … } } (render/subsurface.hpp).
  SubsurfaceSettings subsurface;
  // global_settings { photons { … } }: absent, no photons are shot.
  std::optional<PhotonSettings> photons;
  // The effective language version at the end of parsing: the last #version, or 3.62
  // when the scene never set one (POV-Ray's rule; it decides the gamma handling).
  double language_version = 3.62;
  // Formatted warnings (file:line:col: warning: …), in the order they were found.
  std::vector<std::string> warnings;
};

}  // namespace solidray
