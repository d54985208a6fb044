#include <cmath>

#include "core/error.hpp"
#include "geometry/plane.hpp"
#include "geometry/sphere.hpp"
#include "scene/scene.hpp"

namespace solidray {

double OutputEncoding::encode(double v) const {
  if (!gamma_correct) return v;
  const double linear = working_gamma == 1.0 ? v : std::pow(v, working_gamma);
  // The sRGB transfer function (POV-Ray 3.7's default File_Gamma).
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

namespace {

// Overloaded lambdas for std::visit over PrimitiveDesc.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

std::unique_ptr<Shape> build_shape(const ObjectDesc& object) {
  return std::visit(
      Overloaded{
          [&](const SphereDesc& s) -> std::unique_ptr<Shape> {
            if (!(s.radius > 0)) throw InputError(object.loc, "sphere radius must be positive");
            return std::make_unique<Sphere>(s.centre, s.radius, object.world_from_object, object.inverse);
          },
          [&](const PlaneDesc& p) -> std::unique_ptr<Shape> {
            if (length_squared(p.normal) == 0) throw InputError(object.loc, "plane normal must not be zero");
            return std::make_unique<Plane>(p.normal, p.distance, object.world_from_object, object.inverse);
          },
      },
      object.primitive);
}

OutputEncoding output_encoding(const SceneDescription& desc, std::vector<std::string>& warnings) {
  // POV-Ray 3.7: assumed_gamma G means a film value v stands for v^G, written sRGB-encoded.
  // Without it, a 3.7 scene assumes 1.0 (and POV-Ray warns); an older scene writes linear values.
  if (desc.assumed_gamma) return {true, *desc.assumed_gamma};
  if (desc.language_version >= 3.7) {
    warnings.push_back(format_diagnostic({}, "warning", "assumed_gamma not given; 1.0 assumed as POV-Ray 3.7 does"));
    return {true, 1.0};
  }
  return {false, 1.0};
}

}  // namespace

Scene build_scene(const SceneDescription& desc) {
  Scene scene;
  scene.warnings = desc.warnings;
  const CameraDesc camera = desc.camera.value_or(CameraDesc{});
  if (length_squared(camera.direction) == 0) throw InputError(camera.loc, "camera direction must not be zero");
  if (camera.look_at && length_squared(*camera.look_at - camera.location) == 0)
    throw InputError(camera.loc, "camera look_at is the same point as its location");
  if (camera.angle && !(*camera.angle > 0 && *camera.angle < 180))
    throw InputError(camera.loc, "camera angle must be between 0 and 180 degrees");
  scene.camera = camera_from_povray(camera);

  for (const LightDesc& l : desc.lights) scene.lights.push_back({l.position, l.color, l.shadowless});

  const Texture default_texture;
  for (const ObjectDesc& object : desc.objects) {
    auto shape = build_shape(object);
    shape->attributes.material = static_cast<std::uint32_t>(scene.materials.size());
    shape->attributes.casts_shadow = !object.no_shadow;
    scene.materials.push_back(object.texture.value_or(default_texture));
    (shape->bounds().is_finite() ? scene.finite_objects : scene.infinite_objects) += 1;
    scene.shapes.push_back(std::move(shape));
  }

  scene.background = desc.background;
  scene.ambient_light = desc.ambient_light;
  scene.max_trace_level = desc.max_trace_level;
  scene.language_version = desc.language_version;
  scene.encoding = output_encoding(desc, scene.warnings);

  std::vector<const Shape*> shapes;
  for (const auto& s : scene.shapes) shapes.push_back(s.get());
  scene.accel = std::make_unique<EmbreeScene>(std::move(shapes));
  return scene;
}

}  // namespace solidray
