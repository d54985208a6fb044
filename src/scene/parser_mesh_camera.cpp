// mesh_camera { rays_per_pixel distribution [max_distance] mesh { … }… [smooth] }: the
// camera's meshes and settings, checked as POV-Ray 3.7 checks them (scene/mesh_camera.hpp
// has what the camera draws).

#include <fmt/format.h>

#include <cmath>

#include "scene/parser_impl.hpp"

namespace solidray {

MeshCameraDesc Parser::parse_mesh_camera_body() {
  MeshCameraDesc camera;
  expect("{", "mesh_camera");
  // POV-Ray truncates both numbers (rays 2.5 are 2, distribution 1.7 is 1).
  const Where rays_at = peek().where();
  const double rays = parse_float("the mesh_camera's rays per pixel");
  if (!(rays >= 1) || rays > 1e6) error(rays_at, fmt::format("a mesh_camera needs 1 to 1000000 rays per pixel, not {}", rays));
  camera.rays_per_pixel = static_cast<int>(rays);
  const Where distribution_at = peek().where();
  const double distribution = parse_float("the mesh_camera's distribution type");
  if (!(distribution >= 0 && distribution < 4))
    error(distribution_at, fmt::format("there is no mesh_camera distribution type {} (0 to 3)", distribution));
  camera.distribution = static_cast<int>(distribution);
  auto at_mesh = [&] { return peek()->is_word("mesh") || peek()->is_word("mesh2"); };
  if (peek()->kind == TokenKind::identifier && !at_mesh() && is_object_keyword(peek()->text))
    error_expected("a mesh or mesh2 in mesh_camera", peek());
  if (!at_mesh() && !peek()->is_symbol("}") && !peek()->is_word("smooth"))
    camera.max_distance = parse_float("the mesh_camera's max distance");
  while (at_mesh()) {
    const TokenRef keyword = next();
    std::optional<SceneObject> parsed = parse_object(keyword);
    const ObjectDesc* object = parsed ? std::get_if<ObjectDesc>(&*parsed) : nullptr;
    const MeshDesc* mesh = object ? std::get_if<MeshDesc>(&object->primitive) : nullptr;
    if (!mesh || !mesh->data) error(keyword.where(), "a mesh_camera's mesh must be a mesh or mesh2");
    camera.meshes.push_back({mesh->data, object->world_from_object});
  }
  if (camera.meshes.empty()) error_expected("a mesh or mesh2 in mesh_camera", peek());
  if (peek()->is_word("smooth")) {
    const TokenRef smooth = next();
    if (camera.distribution != 3) error(smooth.where(), "smooth can only be used with mesh_camera distribution 3");
    camera.smooth = true;
  }
  if (camera.distribution == 0 && camera.rays_per_pixel > static_cast<int>(camera.meshes.size()))
    error(rays_at, fmt::format("mesh_camera distribution 0 takes at most one ray per pixel per mesh ({} rays, {} "
                               "mesh{})",
                               camera.rays_per_pixel, camera.meshes.size(), camera.meshes.size() == 1 ? "" : "es"));
  if (camera.distribution >= 2 && camera.rays_per_pixel != 1)
    error(rays_at, fmt::format("mesh_camera distribution {} takes 1 ray per pixel, not {}", camera.distribution,
                               camera.rays_per_pixel));
  if (camera.distribution == 1 && camera.rays_per_pixel > 1)
    warn(rays_at, "mesh_camera distribution 1 draws one ray per pixel, as POV-Ray 3.7 does; the other rays are not "
                  "traced");
  if (camera.distribution == 3 && camera.meshes.front().data->uvs.empty())
    warn(distribution_at,
         "mesh_camera distribution 3 maps the image onto the first mesh's uv_vectors, and it has none: every pixel "
         "is black");
  expect("}", "mesh_camera");
  return camera;
}

}  // namespace solidray
