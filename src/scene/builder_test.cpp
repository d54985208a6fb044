#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "geometry/bounded.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

TEST(Builder, ShapesMaterialsAndCounts) {
  SceneDescription d;
  ObjectDesc sphere{SphereDesc{{0, 0, 5}, 1}};
  sphere.texture = Texture{};
  sphere.texture->pigment.colors = {ColorFT{Color(1, 0, 0)}};
  d.objects.push_back(sphere);
  ObjectDesc floor{PlaneDesc{{0, 1, 0}, -1}};
  floor.no_shadow = true;
  d.objects.push_back(floor);
  d.lights.push_back({{0, 10, 0}, Color(1), false});
  const Scene s = build_scene(d);
  EXPECT_EQ(s.finite_objects, 1);
  EXPECT_EQ(s.infinite_objects, 1);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].pigment.colors[0].rgb, Color(1, 0, 0));
  EXPECT_EQ(s.materials[1].pigment.colors[0].rgb, Color(0));  // POV-Ray's default pigment is black
  EXPECT_FALSE(s.shapes[1]->attributes.casts_shadow);
  const auto hit = s.accel->closest_hit({{0, 0, 0}, {0, 0, 1}}, 0, 1e30);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shape, s.shapes[0].get());
}

// Where bounded_by does something, as measured from POV-Ray 3.7 (builder.cpp, bound()): an
// exact test on CSG, text and polys; a box test on a top-level object in a scene of two
// objects or more; nothing on a split union there.
TEST(Builder, BoundedByWhereItActs) {
  auto bounded = [](const char* source, std::size_t i) {
    const Scene s = build_scene(parse(source));
    return dynamic_cast<const Bounded*>(s.shapes.at(i).get()) != nullptr;
  };
  // Alone: a ball's bound is dropped, a union's, a poly's and a difference's kept.
  EXPECT_FALSE(bounded("sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } }", 0));
  EXPECT_TRUE(bounded("union { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -0.5, 0.5 } } }", 0));
  EXPECT_TRUE(bounded("poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> bounded_by { sphere { 0, 0.5 } } }", 0));
  EXPECT_TRUE(bounded("difference { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -0.5, 0.5 } } }", 0));
  // Beside another object: the ball is culled by its bound's box; the union is split (no
  // bound) unless split_union is off or a child is infinite.
  EXPECT_TRUE(bounded("sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } } sphere { 5, 1 }", 0));
  EXPECT_FALSE(bounded("sphere { 0, 1 } sphere { 5, 1 }", 0));
  EXPECT_FALSE(bounded("union { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -0.5, 0.5 } } } sphere { 5, 1 }", 0));
  EXPECT_TRUE(bounded(
      "union { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -0.5, 0.5 } } split_union off } sphere { 5, 1 }", 0));
  EXPECT_TRUE(bounded("union { sphere { 0, 1 } plane { y, 0 } bounded_by { box { -0.5, 0.5 } } } sphere { 5, 1 }", 0));
  // A part of a CSG object alone in its scene: its bound's box culls rays all the same.
  const Scene s = build_scene(parse("union { sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } } sphere { 3*x, 1 } }"));
  EXPECT_FALSE(s.accel->closest_hit({{0.9, 0, -5}, {0, 0, 1}}, 0, 1e30));  // the ball, beside the box
  const auto hit = s.accel->closest_hit({{0.4, 0, -5}, {0, 0, 1}}, 0, 1e30);
  ASSERT_TRUE(hit);  // through the box: the ball's own surface, outside the box
  EXPECT_NEAR(hit->t, 5 - std::sqrt(1 - 0.16), 1e-9);
}

// no_image / no_reflection (read by the parser into hidden_from) reach a whole object's
// shape; on a part of a CSG object they are warned about once and ignored.
TEST(Builder, HiddenObjectsAndTheirLimits) {
  const std::string text =
      "sphere { <0, 0, 5>, 1 no_image }\n"
      "sphere { <0, 0, 9>, 1 no_reflection no_image off }\n"
      "union { sphere { <5, 0, 5>, 1 no_image } sphere { <5, 0, 9>, 1 no_reflection } }\n";
  const SceneDescription d = parse_scene_text("test.pov", text, ParseOptions{});
  ASSERT_EQ(d.objects.size(), 3u);
  EXPECT_EQ(d.objects[0].hidden_from, 1);
  EXPECT_EQ(d.objects[1].hidden_from, 2);
  const Scene s = build_scene(d);
  EXPECT_EQ(s.shapes[0]->attributes.hidden_from, 1);
  EXPECT_EQ(s.shapes[1]->attributes.hidden_from, 2);
  EXPECT_EQ(s.shapes[2]->attributes.hidden_from, 0);
  int warned = 0;
  for (const std::string& w : s.warnings) warned += w.find("part of a CSG object") != std::string::npos;
  EXPECT_EQ(warned, 1);
}

// vertical_angle on a camera that has no vertical angle for it is warned about; out of
// range it is an error at the camera.
TEST(Builder, VerticalAngleOutsidePerspectiveAndSphericalCamerasIsWarned) {
  auto warnings_of = [](const std::string& camera) {
    const Scene s = build_scene(parse_scene_text("test.pov", camera + "\nsphere { 0, 1 }\n", ParseOptions{}));
    int warned = 0;
    for (const std::string& w : s.warnings) warned += w.find("vertical_angle") != std::string::npos;
    return warned;
  };
  EXPECT_EQ(warnings_of("camera { fisheye location -5*z look_at 0 vertical_angle 30 }"), 1);
  EXPECT_EQ(warnings_of("camera { orthographic location -5*z look_at 0 vertical_angle 30 }"), 1);
  EXPECT_EQ(warnings_of("camera { cylinder 1 location -5*z look_at 0 vertical_angle 30 }"), 1);
  EXPECT_EQ(warnings_of("camera { spherical location -5*z look_at 0 vertical_angle 30 }"), 0);
  EXPECT_EQ(warnings_of("camera { location -5*z look_at 0 vertical_angle 30 }"), 0);
  EXPECT_THROW(warnings_of("camera { location -5*z look_at 0 vertical_angle 180 }"), InputError);
  EXPECT_THROW(warnings_of("camera { spherical location -5*z look_at 0 vertical_angle 400 }"), InputError);
}

// double_illuminate [on|off] reaches the primitives that hits report: a CSG's children
// inherit it, and a clipped object's primitive carries it under the clipping wrapper.
TEST(Builder, DoubleIlluminateReachesEveryPrimitive) {
  const std::string text =
      "sphere { <0, 0, 5>, 1 double_illuminate }\n"
      "sphere { <0, 0, 9>, 1 double_illuminate off }\n"
      "union { sphere { <5, 0, 5>, 1 } sphere { <9, 0, 5>, 1 } double_illuminate }\n"
      "sphere { <0, 5, 5>, 1 clipped_by { plane { y, 5 } } double_illuminate }\n";
  const SceneDescription d = parse_scene_text("test.pov", text, ParseOptions{});
  ASSERT_EQ(d.objects.size(), 4u);
  EXPECT_TRUE(d.objects[0].double_illuminate);
  EXPECT_FALSE(d.objects[1].double_illuminate);
  EXPECT_TRUE(d.warnings.empty());
  const Scene s = build_scene(d);
  EXPECT_TRUE(s.shapes[0]->attributes.double_illuminate);
  EXPECT_FALSE(s.shapes[1]->attributes.double_illuminate);
  for (const Vec3& o : {Vec3(5, 0, 0), Vec3(9, 0, 0), Vec3(0, 4.5, 0)}) {
    const auto hit = s.accel->closest_hit({o, {0, 0, 1}}, 0, 1e30);
    ASSERT_TRUE(hit);
    EXPECT_TRUE(hit->shape->attributes.double_illuminate);
  }
}

// no_shadow inside CSG (POV-Ray 3.7's renders, tests/scenes/no_shadow_parts.pov): a union's
// no_shadow part casts no shadow, so the union's shadow rays walk its crossings (it counts as
// letting light through) and the part's hits are skipped there; a difference's parts cast
// the whole object's shadow whatever they say, and so do the unions inside it.
TEST(Builder, NoShadowPartsOfUnionsOnly) {
  const std::string text =
      "union { sphere { <0, 0, 5>, 1 no_shadow } sphere { <4, 0, 5>, 1 } }\n"
      "difference { sphere { <0, 5, 5>, 1 no_shadow } sphere { <0, 5, 4>, 0.5 } }\n"
      "difference { union { sphere { <0, 9, 5>, 1 no_shadow } sphere { <4, 9, 5>, 1 } } sphere { <0, 9, 3>, 0.5 } }\n";
  const SceneDescription d = parse_scene_text("test.pov", text, ParseOptions{});
  const Scene s = build_scene(d);
  ASSERT_EQ(s.shapes.size(), 3u);
  auto part_at = [&](const Vec3& origin) {
    const auto hit = s.accel->closest_hit({origin, {0, 0, 1}}, 0, 1e30);
    EXPECT_TRUE(hit);
    return hit ? hit->shape : nullptr;
  };
  EXPECT_TRUE(s.shapes[0]->attributes.casts_shadow);
  EXPECT_TRUE(s.shapes[0]->attributes.transmits_light);  // the shadow walk
  EXPECT_FALSE(part_at({0, 0, 0})->attributes.casts_shadow);
  EXPECT_TRUE(part_at({4, 0, 0})->attributes.casts_shadow);
  EXPECT_FALSE(s.shapes[1]->attributes.transmits_light);
  EXPECT_TRUE(part_at({0, 5.9, 0})->attributes.casts_shadow);
  EXPECT_TRUE(part_at({0, 9.9, 0})->attributes.casts_shadow);
  EXPECT_TRUE(s.shadowless_parts);
  EXPECT_TRUE(s.filtered_shadows);
  // Without such a union nothing changes: no walk for opaque scenes.
  const Scene plain = build_scene(parse_scene_text("test.pov", "union { sphere { 0, 1 } sphere { 2*x, 1 } }\n", {}));
  EXPECT_FALSE(plain.shapes[0]->attributes.transmits_light);
  EXPECT_FALSE(plain.filtered_shadows);
}

// interior_texture: parsed on objects and in material {…}, inherited by CSG children on
// its own (a child's own texture keeps the parent's interior_texture), and a second material
// that material_inside points to; objects without one point to themselves.
TEST(Builder, InteriorTextureIsAMaterialOfItsOwnAndInheritedOnItsOwn) {
  const std::string text =
      "sphere { <0, 0, 5>, 1 pigment { rgb <1, 0, 0> } interior_texture { pigment { rgb <0, 1, 0> } } }\n"
      "union { sphere { <3, 0, 5>, 1 pigment { rgb <0, 0, 1> } } sphere { <6, 0, 5>, 1 }\n"
      "  pigment { rgb 1 } interior_texture { pigment { rgb <1, 1, 0> } } }\n"
      "sphere { <9, 0, 5>, 1 material { texture { pigment { rgb 0.5 } } interior_texture { pigment { rgb 0.25 } } } }\n"
      "sphere { <12, 0, 5>, 1 }\n";
  const SceneDescription d = parse_scene_text("test.pov", text, ParseOptions{});
  ASSERT_EQ(d.objects.size(), 4u);
  ASSERT_TRUE(d.objects[0].interior_texture);
  EXPECT_EQ(d.objects[0].interior_texture->pigment.colors[0].rgb, Color(0, 1, 0));
  ASSERT_TRUE(d.objects[2].interior_texture);
  EXPECT_FALSE(d.objects[3].interior_texture);
  const Scene s = build_scene(d);
  EXPECT_TRUE(s.interior_textures);
  EXPECT_TRUE(s.uv_or_part_materials);  // interior textures take the out-of-line shading path
  auto inside_of = [&](const Vec3& from) {
    const auto hit = s.accel->closest_hit({from, {0, 0, 1}}, 0, 1e30);
    EXPECT_TRUE(hit);
    const std::uint32_t m = hit->shape->attributes.material;
    return std::pair{s.materials[m].pigment.colors[0].rgb, s.materials[s.material_inside[m]].pigment.colors[0].rgb};
  };
  EXPECT_EQ(inside_of({0, 0, 0}), std::pair(Color(1, 0, 0), Color(0, 1, 0)));
  EXPECT_EQ(inside_of({3, 0, 0}), std::pair(Color(0, 0, 1), Color(1, 1, 0)));  // own texture, parent's inside
  EXPECT_EQ(inside_of({6, 0, 0}), std::pair(Color(1), Color(1, 1, 0)));
  EXPECT_EQ(inside_of({9, 0, 0}), std::pair(Color(0.5), Color(0.25)));
  EXPECT_EQ(inside_of({12, 0, 0}), std::pair(Color(0), Color(0)));  // none: itself
}

// A lone triangle's outside (TriangleDesc::outside): from the corners' order until a
// transformation is written on it or on a CSG object around it, then POV-Ray's canonical
// order's.
TEST(Builder, TransformationsSetALoneTrianglesOutside) {
  const std::string text =
      "triangle { <-1, -1, 0>, <0, 1, 0>, <1, -1, 0> }\n"
      "triangle { <-1, -1, 0>, <0, 1, 0>, <1, -1, 0> translate 0 }\n"
      "union { triangle { <-1, -1, 0>, <0, 1, 0>, <1, -1, 0> } sphere { 10*x, 1 } translate 0 }\n";
  const SceneDescription d = parse_scene_text("test.pov", text, ParseOptions{});
  ASSERT_EQ(d.objects.size(), 3u);
  EXPECT_EQ(std::get<TriangleDesc>(d.objects[0].primitive).outside, Vec3(0, 0, 0));
  EXPECT_LT(std::get<TriangleDesc>(d.objects[1].primitive).outside.z, 0);
  EXPECT_TRUE(d.objects[2].transformed);
  const Scene s = build_scene(d);
  const Ray ray{{0.01, 0.02, -5}, {0, 0, 1}};
  auto inside = [&](std::size_t i) {
    const Shape* shape = s.shapes[i].get();
    const auto hit = shape->intersect(ray, 0, 100);
    EXPECT_TRUE(hit);
    return hit && seen_from_inside(ray, *hit);
  };
  EXPECT_TRUE(inside(0));   // clockwise from the ray's side: its inside
  EXPECT_FALSE(inside(1));  // transformed: the canonical order's outside, −z
  EXPECT_FALSE(inside(2));  // the union's translate counts
}

// Children without a texture of their own share their parent's material (one per texture
// and interior), children with their own get theirs, and a shared transparent material
// still marks every shape that uses it as letting light through.
TEST(Builder, ChildrenThatInheritATextureShareItsMaterial) {
  SceneDescription d;
  CsgDesc dimpled{CsgDesc::Kind::difference, {}};
  dimpled.children.push_back(ObjectDesc{SphereDesc{{0, 0, 5}, 1}});
  for (int i = 0; i < 50; ++i) dimpled.children.push_back(ObjectDesc{SphereDesc{{0.02 * i - 0.5, 1, 5}, 0.1}});
  ObjectDesc painted{SphereDesc{{0, -1, 5}, 0.1}};
  painted.texture = Texture{};
  painted.texture->pigment.colors = {ColorFT{Color(0, 1, 0)}};
  dimpled.children.push_back(painted);
  ObjectDesc ball{dimpled};
  ball.texture = Texture{};
  ball.texture->pigment.colors = {ColorFT{Color(1, 1, 1), 0, 0.5}};  // transmit 0.5
  d.objects.push_back(ball);
  ObjectDesc plain{SphereDesc{{5, 0, 5}, 1}};
  d.objects.push_back(plain);
  const Scene s = build_scene(d);
  // The ball's 51 primitives share one material; the painted child and the plain sphere
  // (no texture, but its own interior as a top-level object) have theirs.
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].pigment.colors[0].transmit, 0.5);
  EXPECT_EQ(s.materials[1].pigment.colors[0].rgb, Color(0, 1, 0));
  EXPECT_EQ(s.materials[2].pigment.colors[0].rgb, Color(0));
  EXPECT_TRUE(s.any_transparent);
  ASSERT_EQ(s.shapes.size(), 2u);
  EXPECT_TRUE(s.shapes[0]->attributes.transmits_light);
  EXPECT_FALSE(s.shapes[1]->attributes.transmits_light);
  // A ray through a dimple-free part of the ball reports the base sphere with material 0.
  const auto hit = s.accel->closest_hit({{0, 0, 0}, {0, -0.1, 1}}, 0, 1e30);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shape->attributes.material, 0u);
}

TEST(Builder, BadGeometryIsAnInputErrorAtTheObject) {
  SceneDescription d;
  auto file = std::make_shared<SourceFile>(SourceFile{"s.pov", "sphere { 0, -1 }\n"});
  ObjectDesc sphere{SphereDesc{{0, 0, 0}, -1}};
  sphere.loc = {file, 1, 1};
  d.objects.push_back(sphere);
  try {
    build_scene(d);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 1u);
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos);
  }
}

// A polygon's points off one plane are an error at the statement (POV-Ray silently draws
// nothing); on one line they make a polygon that is never seen, with a warning.
TEST(Builder, PolygonPointsMustBeCoplanar) {
  SceneDescription d;
  auto file = std::make_shared<SourceFile>(SourceFile{"s.pov", "\n  polygon { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1, 0.01> }\n"});
  ObjectDesc polygon{PolygonDesc{{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.01}}}}};
  polygon.loc = {file, 2, 3};
  d.objects.push_back(polygon);
  try {
    build_scene(d);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2u);
    EXPECT_EQ(e.loc().column, 3u);
    EXPECT_NE(std::string(e.what()).find("not coplanar"), std::string::npos) << e.what();
  }
  d.objects[0].primitive = PolygonDesc{{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}}};
  const Scene s = build_scene(d);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("degenerate polygon"), std::string::npos);
}

// The projections' angles are checked as POV-Ray checks them: a perspective camera's lies in
// (0, 180); a fisheye, ultra_wide_angle, cylinder, panoramic or omnimax camera takes any that
// is not negative.
TEST(Builder, CameraAnglesFollowTheProjection) {
  SceneDescription d;
  d.camera = CameraDesc{};
  d.camera->type = "fisheye";
  d.camera->angle = 400;
  EXPECT_EQ(build_scene(d).camera.projection, Projection::fisheye);
  d.camera->angle = 0;
  EXPECT_NO_THROW(build_scene(d));
  d.camera->angle = -10;
  EXPECT_THROW(build_scene(d), InputError);
  d.camera->type = "cylinder";
  d.camera->cylinder_type = 3;
  d.camera->angle = 720;
  EXPECT_EQ(build_scene(d).camera.projection, Projection::cylinder_3);
  d.camera->type = "panoramic";
  EXPECT_EQ(build_scene(d).camera.projection, Projection::panoramic);
  d.camera->type = "omnimax";  // the angle is not used, but may not be negative
  EXPECT_EQ(build_scene(d).camera.projection, Projection::omnimax);
  d.camera->angle = -1;
  EXPECT_THROW(build_scene(d), InputError);
  d.camera->angle = 720;
  d.camera->type.reset();
  EXPECT_THROW(build_scene(d), InputError);  // a perspective camera's 720°
}

TEST(Builder, EmptyIntersectionWarnsAndIsNeverHit) {
  SceneDescription d;
  auto file = std::make_shared<SourceFile>(SourceFile{"s.pov", "intersection { … }\n"});
  ObjectDesc a{SphereDesc{{0, 0, 5}, 1}}, b{SphereDesc{{5, 0, 5}, 1}};
  ObjectDesc empty{CsgDesc{CsgDesc::Kind::intersection, {a, b}}};
  empty.loc = {file, 1, 1};
  d.objects.push_back(empty);
  const Scene s = build_scene(d);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("s.pov:1:1: warning: this intersection is empty"), std::string::npos);
  EXPECT_FALSE(s.accel->closest_hit({{0, 0, 0}, {0, 0, 1}}, 0, 1e30));
}

TEST(Builder, GammaFollowsPovRay37) {
  SceneDescription d;
  d.assumed_gamma = 1.0;
  Scene s = build_scene(d);
  EXPECT_TRUE(s.encoding.gamma_correct);
  // research/povray.md §2: rgb 0.5 with assumed_gamma 1 is written as 188.
  EXPECT_EQ(std::lround(s.encoding.encode(0.5) * 255), 188);
  d.assumed_gamma = 2.2;
  s = build_scene(d);
  EXPECT_EQ(std::lround(s.encoding.encode(0.5) * 255), 128);
  d.assumed_gamma.reset();
  d.language_version = 3.6;  // no assumed_gamma in an old scene: linear output
  s = build_scene(d);
  EXPECT_EQ(std::lround(s.encoding.encode(0.5) * 255), 128);
  d.language_version = 3.7;  // a 3.7 scene without it: 1.0, with a warning
  s = build_scene(d);
  EXPECT_EQ(std::lround(s.encoding.encode(0.5) * 255), 188);
  EXPECT_FALSE(s.warnings.empty());
}

// Camera rays start inside the objects that hold the eye, outermost first: a hollow sphere
// of media around a glass box around the eye gives [sphere, box]; objects that do not hold
// the eye, and a scene whose camera is outside everything, add nothing.
TEST(Builder, TheCameraStartsInsideTheObjectsThatHoldIt) {
  const Scene inside = build_scene(parse(
      "camera { location 0 look_at z }\n"
      "sphere { 0, 20 hollow pigment { rgbt 1 } interior { media { absorption 0.1 } } }\n"
      "sphere { <0, 0, 5>, 1 pigment { rgb 1 } }\n"
      "box { -1, 1 pigment { rgbf 1 } interior { ior 1.4 } }\n"
      "plane { y, -2 pigment { rgb 1 } }\n"));
  ASSERT_EQ(inside.camera_interiors.size(), 2u);
  EXPECT_TRUE(inside.interiors[inside.camera_interiors[0]].media.size() == 1);
  EXPECT_DOUBLE_EQ(inside.interiors[inside.camera_interiors[1]].ior, 1.4);

  const Scene outside = build_scene(parse(
      "camera { location <0, 0, -30> look_at z }\n"
      "sphere { 0, 20 hollow pigment { rgbt 1 } interior { media { absorption 0.1 } } }\n"
      "plane { y, -2 pigment { rgb 1 } }\n"));
  EXPECT_TRUE(outside.camera_interiors.empty());

  // A hollow sphere of media in a union that is not hollow (advanced/abyss.pov): the eye is
  // in the sphere, not in the union's other part, which the view ray crosses whole first;
  // the media stay (POV-Ray keeps them too).
  const Scene in_union = build_scene(parse(
      "camera { location 0 look_at z }\n"
      "union {\n"
      "  box { <-1, -1, 3>, <1, 1, 4> pigment { rgb 1 } }\n"
      "  sphere { 0, 20 hollow pigment { rgbt 1 } interior { media { absorption 0.1 } } }\n"
      "}\n"));
  ASSERT_EQ(in_union.camera_interiors.size(), 1u);
  EXPECT_EQ(in_union.interiors[in_union.camera_interiors[0]].media.size(), 1u);
  EXPECT_FALSE(in_union.camera_in_solid);
  EXPECT_TRUE(in_union.any_media);
  // The same with a part the view ray enters through one primitive and leaves through
  // another (a ball cut by a plane, entered on the cut face: abyss.pov's submarine); the
  // crossings are matched by interior.
  const Scene cut_part = build_scene(parse(
      "camera { location 0 look_at z }\n"
      "union {\n"
      "  difference { sphere { <0, 0, 5>, 1 } plane { z, 5 inverse } pigment { rgb 1 } }\n"
      "  sphere { 0, 20 hollow pigment { rgbt 1 } interior { media { absorption 0.1 } } }\n"
      "}\n"));
  ASSERT_EQ(cut_part.camera_interiors.size(), 1u);
  EXPECT_EQ(cut_part.interiors[cut_part.camera_interiors[0]].media.size(), 1u);
  EXPECT_FALSE(cut_part.camera_in_solid);
  EXPECT_TRUE(cut_part.any_media);
  // Inside a part that is not hollow, the media go (with a warning at the object).
  const Scene in_solid = build_scene(parse(
      "camera { location 0 look_at z }\n"
      "sphere { 0, 20 hollow pigment { rgbt 1 } interior { media { absorption 0.1 } } }\n"
      "box { -1, 1 pigment { rgbf 1 } }\n"));
  EXPECT_TRUE(in_solid.camera_in_solid);
  EXPECT_FALSE(in_solid.any_media);

  // A half-space the view ray never leaves (the camera under a plane, looking along it) is
  // found along another axis.
  const Scene under = build_scene(parse(
      "camera { location 0 look_at z }\n"
      "plane { y, 1 pigment { rgbf 1 } interior { ior 1.33 } }\n"));
  ASSERT_EQ(under.camera_interiors.size(), 1u);
  EXPECT_DOUBLE_EQ(under.interiors[under.camera_interiors[0]].ior, 1.33);
}

// A lemon's inner radius too small is replaced by the smallest one, with a warning at the
// object (POV-Ray 3.7.1's documented rule); end radii must not be negative.
TEST(Builder, LemonInnerRadiusTooSmallWarns) {
  SceneDescription d;
  auto file = std::make_shared<SourceFile>(SourceFile{"s.pov", "lemon { <0, 0, 0>, 0.5, <0, 1, 0>, 0.5, 0.1 }\n"});
  ObjectDesc lemon{LemonDesc{{0, 0, 0}, {0, 1, 0}, 0.5, 0.5, 0.1, false}};
  lemon.loc = {file, 1, 1};
  d.objects.push_back(lemon);
  const Scene s = build_scene(d);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("s.pov:1:1: warning: the lemon's inner radius 0.1 is too small"), std::string::npos)
      << s.warnings[0];
  d.objects[0].primitive = LemonDesc{{0, 0, 0}, {0, 1, 0}, -0.5, 0.5, 1, false};
  EXPECT_THROW(build_scene(d), InputError);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// Blob components with textures of their own: each a material, moved with the blob into world
// space; an untextured component shows the blob's texture (here the union's, inherited); the
// shape takes the per-part shading path. A blob without component textures does not.
TEST(Builder, BlobComponentTexturesAreMaterialsOfTheirOwn) {
  const std::string text =
      "union { blob { threshold 0.5\n"
      "    sphere { <-0.5, 0, 0>, 1, 1 pigment { gradient x } }\n"
      "    sphere { <0.5, 0, 0>, 1, 1 }\n"
      "    translate <0.25, 0, 5> }\n"
      "  pigment { rgb <0, 0, 1> } }\n"
      "blob { threshold 0.5 sphere { <10, 0, 5>, 1, 1 } pigment { rgb 1 } }\n";
  const Scene s = build_scene(parse_scene_text("test.pov", text, ParseOptions{}));
  EXPECT_TRUE(s.uv_or_part_materials);
  const Ray ray{{0, 0, 0}, {0, 0, 1}};
  const auto hit = s.accel->closest_hit(ray, 0, 1e30);
  ASSERT_TRUE(hit);
  ASSERT_TRUE(hit->shape->attributes.part_materials);
  const Shape::PartMaterials parts = hit->shape->part_materials(ray, *hit);
  ASSERT_EQ(parts.count, 2);  // x = 0 is within reach of both (blob space x = −0.25)
  EXPECT_NE(parts.material[0], hit->shape->attributes.material);
  EXPECT_EQ(parts.material[1], hit->shape->attributes.material);  // the untextured one: the blob's
  EXPECT_EQ(s.materials[parts.material[1]].pigment.at({0, 0, 5}).rgb, Color(0, 0, 1));
  // The gradient moved with the blob: 0.75 at world x = 1 (blob space x = 0.75).
  EXPECT_NEAR(s.materials[parts.material[0]].pigment.at({1.0, 0, 5}).rgb.r, 0.75, 1e-9);
  EXPECT_GT(parts.weight[0], parts.weight[1]);  // nearer the first component's centre
  const auto plain = s.accel->closest_hit({{10, 0, 0}, {0, 0, 1}}, 0, 1e30);
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->shape->attributes.part_materials);
}

}  // namespace
}  // namespace solidray
