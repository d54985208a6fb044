#include "scene/parser_construction.hpp"

#include <cmath>

#include "geometry/triangle.hpp"

namespace solidray {

namespace {

thread_local Texture default_texture_value;  // the parse running on this thread

}  // namespace

const Texture& default_texture() { return default_texture_value; }
void set_default_texture(const Texture& texture) { default_texture_value = texture; }

Texture& texture_of(ObjectDesc& object) {
  if (!object.texture) object.texture = default_texture_value;
  return *object.texture;
}

void transform_object(ObjectDesc& object, const Transform& t) {
  if (auto* tri = std::get_if<TriangleDesc>(&object.primitive); tri && !tri->smooth) {
    const Transform& w = object.world_from_object;
    tri->outside = pov_triangle_outside_after(w.point(tri->a), w.point(tri->b), w.point(tri->c), t);
  }
  object.transformed = true;
  object.world_from_object = object.world_from_object.then(t);
  if (object.texture) object.texture->move_with_object(t);
  if (object.interior_texture) object.interior_texture->move_with_object(t);
  if (object.interior) transform_media(object.interior->media, t);  // media move with their object
}

void transform_light(LightDesc& light, const Transform& t) {
  light.position = t.point(light.position);
  light.point_at = t.point(light.point_at);
  if (light.area) {
    light.area->axis1 = t.vector(light.area->axis1);
    light.area->axis2 = t.vector(light.area->axis2);
  }
  for (ObjectDesc& shape : light.looks_like) transform_object(shape, t);
  for (ObjectDesc& shape : light.projected_through) transform_object(shape, t);
}

void transform_scene_object(SceneObject& object, const Transform& t) {
  if (auto* o = std::get_if<ObjectDesc>(&object))
    transform_object(*o, t);
  else
    transform_light(std::get<LightDesc>(object), t);
}

void transform_texture(Texture& texture, const Transform& t) { texture.transform(t); }

void transform_pigment(Pigment& pigment, const Transform& t) {
  pigment.transform(t);
}

Vec3 nonzero_scale(const Vec3& s, bool& fixed) {
  Vec3 out = s;
  fixed = false;
  for (int i = 0; i < 3; ++i) {
    if (out[i] == 0) {
      out[i] = 1;
      fixed = true;
    }
  }
  return out;
}

std::optional<Transform> povray_matrix(const std::array<double, 12>& v) {
  const Matrix4 m = Matrix4::from_povray_rows(v);
  if (std::abs(m.determinant3()) < 1e-14) return std::nullopt;
  return Transform(m);
}


}  // namespace solidray
