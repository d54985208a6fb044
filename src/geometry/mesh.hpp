#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// The buffers of a triangle mesh, in the mesh's object space: shared (std::shared_ptr) by
// every object that uses the same declared mesh, and by the Embree geometry built from it
// (accel/embree_scene.cpp hands these very arrays to Embree, without a copy).
//
// Vertices are single precision, as POV-Ray keeps them; every test converts them to double,
// so the BVH path and the Embree path agree on the same exact triangles. Built with
// MeshData::finish(), which validates and drops degenerate triangles; the data is immutable
// (const) from then on. The mesh's own BVH (for Mesh::intersect, spans and inside: CSG,
// clipping, inverse) is built on first use, once, thread-safely: a mesh drawn only through
// Embree never pays for it.
struct MeshData {
  static constexpr std::uint32_t flat = 0xFFFFFFFFu;

  // x, y, z per vertex, then one padding float (Embree reads 16 bytes at the last vertex).
  std::vector<float> vertices;
  std::vector<float> normals;               // x, y, z per vertex normal
  std::vector<std::uint32_t> indices;       // a, b, c (vertex indices) per triangle
  std::vector<std::uint32_t> normal_indices;  // a, b, c per triangle, or `flat` three times; empty: all flat
  // uv_vectors for uv_mapping: u, v per uv vertex, and a, b, c (indices into them) per
  // triangle. Both empty for a mesh without them (then every point's uv is (0, 0), as in
  // POV-Ray): a mesh without uvs stores nothing per triangle for them.
  std::vector<float> uvs;
  std::vector<std::uint32_t> uv_indices;
  // texture_list: a, b, c per triangle, indices into the mesh's list of textures (the same
  // three for a triangle with one texture, three for a texture per vertex; `own_texture`
  // for a triangle that has none: the object's). Empty for a mesh without texture_list.
  static constexpr std::uint32_t own_texture = 0xFFFFFFFFu;
  std::vector<std::uint32_t> texture_indices;
  std::uint32_t texture_count = 0;  // the size of the list texture_indices index
  // inside_vector: the mesh is a closed solid, and a point is inside when a ray from it
  // along this vector crosses the surface an odd number of times (as POV-Ray does).
  std::optional<Vec3> inside_vector;

  struct Node {  // BVH node: a float box, then either two children or a run of triangles
    float lo[3], hi[3];
    std::uint32_t first;  // leaf: first triangle; inner: the first child (the second is first + 1)
    std::uint32_t count;  // triangles in a leaf, 0 for an inner node
  };
  // The BVH, built by bvh(): nodes, and the triangles in leaf order (a leaf's run indexes this).
  struct Bvh {
    std::vector<Node> nodes;
    std::vector<std::uint32_t> order;
  };
  const Bvh& bvh() const;

  std::size_t vertex_count() const { return vertices.empty() ? 0 : (vertices.size() - 1) / 3; }
  std::size_t triangle_count() const { return indices.size() / 3; }
  Vec3 vertex(std::uint32_t i) const {
    const float* v = &vertices[3 * static_cast<std::size_t>(i)];
    return {v[0], v[1], v[2]};
  }
  Vec3 normal_at(std::uint32_t i) const {
    const float* v = &normals[3 * static_cast<std::size_t>(i)];
    return {v[0], v[1], v[2]};
  }
  // The barycentric weights (of corners b and c; a's is 1 − wb − wc) of the point p in the
  // plane of triangle t.
  void barycentric(std::size_t t, const Vec3& p, double& wb, double& wc) const;
  void add_vertex(const Vec3& p);  // before finish(): appends (keeps the padding float last)
  // Validates the indices (throws std::invalid_argument) and drops degenerate triangles
  // (returns how many); computes the bounds.
  std::size_t finish();
  Bounds3 object_bounds() const { return bounds_; }

 private:
  Bounds3 bounds_;
  mutable std::once_flag bvh_once_;
  mutable Bvh bvh_;
};

// A mesh object: shared MeshData placed by world_from_object. A closed mesh (inside_vector)
// is a solid: inside() counts crossings along the inside vector, spans() pairs the sorted
// crossings of the ray. Without inside_vector it is an open surface like Triangle (inside
// is false, spans empty; see geometry/triangle.hpp for what that means in CSG).
// Hit::part is the triangle index; the normal is the flat face normal, or for a smooth
// triangle the barycentric interpolation of its vertex normals.
class Mesh final : public TransformedShape {
 public:
  Mesh(std::shared_ptr<const MeshData> data, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  const std::shared_ptr<const MeshData>& data() const { return data_; }
  bool solid() const { return data_->inside_vector.has_value(); }
  // The exact (double) t where the world-space ray meets triangle `tri`'s plane, when it
  // crosses the triangle (edges included) with t in (t_min, t_max); used by the Embree path.
  std::optional<double> triangle_t(const Ray& ray, std::uint32_t tri, double t_min, double t_max,
                                   bool lenient = false) const;
  // The scene's material for each entry of the mesh's texture list (MeshData::texture_indices),
  // set by the scene builder together with attributes.part_materials.
  void set_texture_materials(std::vector<std::uint32_t> materials) { texture_materials_ = std::move(materials); }
  PartMaterials part_materials(const Ray& ray, const Hit& hit) const override;
  // POV-Ray's outside of a mesh triangle is the side −(b − a) × (c − a) points to in object
  // space, carried to the world by the inverse transpose (a mirror does not turn it over,
  // unlike a lone triangle's), whatever its vertex normals; `inverse` turns it over.
  Vec3 outside_normal(const Ray& ray, const Hit& hit) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  std::shared_ptr<const MeshData> data_;
  std::vector<std::uint32_t> texture_materials_;
  Bounds3 bounds_;
};

}  // namespace solidray
