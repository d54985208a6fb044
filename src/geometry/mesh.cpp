#include "geometry/mesh.hpp"
#include "geometry/surface_uv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace solidray {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Möller–Trumbore in double, edges and vertices included. Returns the t of the crossing;
// with `lenient` the barycentric test is skipped (the caller already knows it is a hit).
bool crossing(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double& t,
              bool lenient = false) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = cross(d, e2);
  const double det = dot(e1, p);
  if (det == 0 || !std::isfinite(det)) return false;
  const double inv = 1 / det;
  const Vec3 s = o - a;
  const double u = dot(s, p) * inv;
  if (!lenient && (u < 0 || u > 1)) return false;
  const Vec3 q = cross(s, e1);
  const double v = dot(d, q) * inv;
  if (!lenient && (v < 0 || u + v > 1)) return false;
  t = dot(e2, q) * inv;
  return std::isfinite(t);
}

// Slab test of a float box against a double ray; [t0, t1] narrows to the box's interval.
bool box_hit(const MeshData::Node& n, const Vec3& o, const Vec3& inv_d, double t0, double t1) {
  const double oc[3] = {o.x, o.y, o.z}, id[3] = {inv_d.x, inv_d.y, inv_d.z};
  for (int k = 0; k < 3; ++k) {
    if (std::isinf(id[k])) {  // the ray is parallel to this slab
      if (oc[k] < n.lo[k] || oc[k] > n.hi[k]) return false;
      continue;
    }
    double a = (n.lo[k] - oc[k]) * id[k], b = (n.hi[k] - oc[k]) * id[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

struct BuildItem {
  float lo[3], hi[3];
  float centre[3];
};

}  // namespace

void MeshData::add_vertex(const Vec3& p) {
  if (!vertices.empty()) vertices.pop_back();
  vertices.push_back(static_cast<float>(p.x));
  vertices.push_back(static_cast<float>(p.y));
  vertices.push_back(static_cast<float>(p.z));
  vertices.push_back(0);
}

std::size_t MeshData::finish() {
  if (vertices.empty()) vertices.push_back(0);
  if ((vertices.size() - 1) % 3 != 0) throw std::invalid_argument("mesh vertex buffer has a partial vertex");
  if (indices.size() % 3 != 0) throw std::invalid_argument("mesh index buffer has a partial triangle");
  const std::size_t nv = vertex_count(), nn = normals.size() / 3;
  const bool has_normals = !normal_indices.empty();
  if (has_normals && normal_indices.size() != indices.size())
    throw std::invalid_argument("mesh normal indices do not match its triangles");
  for (std::uint32_t i : indices)
    if (i >= nv) throw std::invalid_argument("a mesh vertex index is out of range");
  for (std::uint32_t i : normal_indices)
    if (i != flat && i >= nn) throw std::invalid_argument("a mesh normal index is out of range");
  const bool has_uvs = !uv_indices.empty(), has_textures = !texture_indices.empty();
  if (has_uvs && uv_indices.size() != indices.size()) throw std::invalid_argument("mesh uv indices do not match its triangles");
  for (std::uint32_t i : uv_indices)
    if (i >= uvs.size() / 2) throw std::invalid_argument("a mesh uv index is out of range");
  if (has_textures && texture_indices.size() != indices.size())
    throw std::invalid_argument("mesh texture indices do not match its triangles");
  for (std::uint32_t i : texture_indices)
    if (i != own_texture && i >= texture_count) throw std::invalid_argument("a mesh texture index is out of range");

  // Drop degenerate triangles (zero area: they are never hit).
  std::size_t kept = 0, n = triangle_count();
  for (std::size_t t = 0; t < n; ++t) {
    const Vec3 a = vertex(indices[3 * t]), b = vertex(indices[3 * t + 1]), c = vertex(indices[3 * t + 2]);
    const Vec3 fn = cross(b - a, c - a);
    if (!(length_squared(fn) > 0) || !std::isfinite(length_squared(fn))) continue;
    for (int k = 0; k < 3; ++k) {
      indices[3 * kept + k] = indices[3 * t + k];
      if (has_normals) normal_indices[3 * kept + k] = normal_indices[3 * t + k];
      if (has_uvs) uv_indices[3 * kept + k] = uv_indices[3 * t + k];
      if (has_textures) texture_indices[3 * kept + k] = texture_indices[3 * t + k];
    }
    ++kept;
  }
  const std::size_t dropped = n - kept;
  indices.resize(3 * kept);
  if (has_normals) normal_indices.resize(3 * kept);
  if (has_uvs) uv_indices.resize(3 * kept);
  if (has_textures) texture_indices.resize(3 * kept);
  indices.shrink_to_fit();
  normal_indices.shrink_to_fit();
  uv_indices.shrink_to_fit();
  texture_indices.shrink_to_fit();
  bounds_ = Bounds3{};
  for (std::uint32_t v : indices) bounds_.grow(vertex(v));
  return dropped;
}

const MeshData::Bvh& MeshData::bvh() const {
  std::call_once(bvh_once_, [this] {
    const std::size_t n = triangle_count();
    std::vector<Node>& nodes = bvh_.nodes;

    // BVH: median split along the widest axis of the centres, leaves of at most 4 triangles.
    std::vector<BuildItem> items(n);
    for (std::size_t t = 0; t < n; ++t) {
      BuildItem& it = items[t];
      for (int k = 0; k < 3; ++k) {
        const float x0 = vertices[3 * indices[3 * t] + k], x1 = vertices[3 * indices[3 * t + 1] + k],
                    x2 = vertices[3 * indices[3 * t + 2] + k];
        it.lo[k] = std::min({x0, x1, x2});
        it.hi[k] = std::max({x0, x1, x2});
        it.centre[k] = 0.5f * it.lo[k] + 0.5f * it.hi[k];
      }
    }
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    nodes.clear();
    nodes.reserve(n / 2 + 1);
    constexpr std::size_t leaf_size = 4;
    struct Task {
      std::uint32_t node, begin, end;
    };
    std::vector<Task> stack;
    auto new_node = [&](std::uint32_t begin, std::uint32_t end) {
      Node node{};
      for (int k = 0; k < 3; ++k) {
        node.lo[k] = std::numeric_limits<float>::infinity();
        node.hi[k] = -std::numeric_limits<float>::infinity();
      }
      for (std::uint32_t i = begin; i < end; ++i)
        for (int k = 0; k < 3; ++k) {
          node.lo[k] = std::min(node.lo[k], items[order[i]].lo[k]);
          node.hi[k] = std::max(node.hi[k], items[order[i]].hi[k]);
        }
      for (int k = 0; k < 3; ++k) {  // one float ulp outward: the double slab test never misses
        node.lo[k] = std::nextafter(node.lo[k], -std::numeric_limits<float>::infinity());
        node.hi[k] = std::nextafter(node.hi[k], std::numeric_limits<float>::infinity());
      }
      node.first = begin;
      node.count = end - begin;
      nodes.push_back(node);
      return static_cast<std::uint32_t>(nodes.size() - 1);
    };
    if (n > 0) stack.push_back({new_node(0, static_cast<std::uint32_t>(n)), 0, static_cast<std::uint32_t>(n)});
    // Depth first, first child right after its parent.
    while (!stack.empty()) {
      const Task task = stack.back();
      stack.pop_back();
      if (task.end - task.begin <= leaf_size) continue;
      float clo[3], chi[3];
      for (int k = 0; k < 3; ++k) {
        clo[k] = std::numeric_limits<float>::infinity();
        chi[k] = -std::numeric_limits<float>::infinity();
      }
      for (std::uint32_t i = task.begin; i < task.end; ++i)
        for (int k = 0; k < 3; ++k) {
          clo[k] = std::min(clo[k], items[order[i]].centre[k]);
          chi[k] = std::max(chi[k], items[order[i]].centre[k]);
        }
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
      const std::uint32_t mid = task.begin + (task.end - task.begin) / 2;
      std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
                       [&](std::uint32_t a, std::uint32_t b) {
                         const float ca = items[a].centre[axis], cb = items[b].centre[axis];
                         return ca < cb || (ca == cb && a < b);
                       });
      nodes[task.node].count = 0;
      const std::uint32_t left = new_node(task.begin, mid);
      const std::uint32_t right = new_node(mid, task.end);  // always left + 1
      nodes[task.node].first = left;
      stack.push_back({right, mid, task.end});
      stack.push_back({left, task.begin, mid});
    }
    nodes.shrink_to_fit();
    bvh_.order = std::move(order);  // a leaf's triangles: order[first .. first + count)
  });
  return bvh_;
}

namespace {

// Visits every triangle whose leaf box the ray (o, d) crosses within [t0, t1]; visit(tri)
// returns the new t1 (nearest-hit queries shrink it).
template <class Visit>
void traverse(const MeshData& m, const Vec3& o, const Vec3& d, double t0, double t1, Visit&& visit) {
  const MeshData::Bvh& bvh = m.bvh();
  if (bvh.nodes.empty()) return;
  const Vec3 inv_d(1 / d.x, 1 / d.y, 1 / d.z);
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t ni = stack[--top];
    const MeshData::Node& node = bvh.nodes[ni];
    if (!box_hit(node, o, inv_d, t0, t1)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) t1 = visit(bvh.order[i], t1);
      continue;
    }
    // Nearer child first: the one whose split side the ray's origin lies on.
    const std::uint32_t left = node.first, right = node.first + 1;
    const MeshData::Node& l = bvh.nodes[left];
    const int axis = (d.x != 0 ? 0 : d.y != 0 ? 1 : 2);
    const double dir = axis == 0 ? d.x : axis == 1 ? d.y : d.z;
    const bool left_first = (dir > 0) == (l.lo[axis] <= bvh.nodes[right].lo[axis]);
    if (top + 2 > 128) throw std::runtime_error("mesh BVH too deep");
    if (left_first) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
}

}  // namespace

Mesh::Mesh(std::shared_ptr<const MeshData> data, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), data_(std::move(data)) {
  const Bounds3 b = data_->object_bounds();
  bounds_ = b.empty() ? b : world_from_object.bounds(b);
  attributes.smooth_normals = !data_->normal_indices.empty();
}

Bounds3 Mesh::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return bounds_;
}

std::optional<Hit> Mesh::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  const MeshData& m = *data_;
  std::optional<Hit> best;
  traverse(m, r.origin, r.direction, t_min, t_max, [&](std::uint32_t tri, double t1) {
    double t;
    if (crossing(r.origin, r.direction, m.vertex(m.indices[3 * tri]), m.vertex(m.indices[3 * tri + 1]),
                 m.vertex(m.indices[3 * tri + 2]), t) &&
        t > t_min && (t < t1 || (best && t == t1 && static_cast<std::int32_t>(tri) < best->part))) {
      best = Hit{t, this, static_cast<std::int32_t>(tri), false};
      return t;
    }
    return t1;
  });
  return best;
}

std::optional<double> Mesh::triangle_t(const Ray& ray, std::uint32_t tri, double t_min, double t_max,
                                       bool lenient) const {
  const Ray r = object_ray(ray);
  const MeshData& m = *data_;
  double t;
  if (!crossing(r.origin, r.direction, m.vertex(m.indices[3 * tri]), m.vertex(m.indices[3 * tri + 1]),
                m.vertex(m.indices[3 * tri + 2]), t, lenient))
    return std::nullopt;
  if (!(t > t_min && t < t_max)) return std::nullopt;
  return t;
}

Vec3 Mesh::outside_normal(const Ray&, const Hit& hit) const {
  const MeshData& m = *data_;
  const std::size_t t = static_cast<std::size_t>(hit.part);
  const Vec3 a = m.vertex(m.indices[3 * t]), b = m.vertex(m.indices[3 * t + 1]), c = m.vertex(m.indices[3 * t + 2]);
  const Vec3 n = world_from_object().normal(cross(b - a, c - a));
  return inverted() ? n : -n;
}

Vec3 Mesh::object_normal(const Vec3& p, std::int32_t part) const {
  const MeshData& m = *data_;
  const std::size_t t = static_cast<std::size_t>(part);
  const Vec3 a = m.vertex(m.indices[3 * t]), b = m.vertex(m.indices[3 * t + 1]), c = m.vertex(m.indices[3 * t + 2]);
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 face = cross(e1, e2);
  if (m.normal_indices.empty() || m.normal_indices[3 * t] == MeshData::flat) return face;
  double v, u;
  m.barycentric(t, p, v, u);
  // As POV-Ray 3.7: each vertex normal is made unit, kept on the side it was written on (a
  // mesh, unlike a smooth_triangle, keeps a triangle whose vertex normals point to both sides;
  // the shading turns the interpolated normal to the ray), and interpolated. A zero one
  // becomes the face normal.
  const Vec3 unit_face = normalize(face);
  auto oriented = [&](std::uint32_t i) {
    const Vec3 vn = m.normal_at(i);
    if (!(length_squared(vn) > 0)) return unit_face;
    return normalize(vn);
  };
  const Vec3 n = (1 - v - u) * oriented(m.normal_indices[3 * t]) + v * oriented(m.normal_indices[3 * t + 1]) +
                 u * oriented(m.normal_indices[3 * t + 2]);
  return length_squared(n) > 0 ? n : face;
}

bool Mesh::object_inside(const Vec3& p) const {
  if (!solid()) return false;
  const MeshData& m = *data_;
  const Vec3 d = *m.inside_vector;
  std::size_t crossings = 0;
  traverse(m, p, d, 0, infinity, [&](std::uint32_t tri, double t1) {
    double t;
    if (crossing(p, d, m.vertex(m.indices[3 * tri]), m.vertex(m.indices[3 * tri + 1]),
                 m.vertex(m.indices[3 * tri + 2]), t) &&
        t > 0)
      ++crossings;
    return t1;
  });
  return crossings % 2 == 1;
}

void Mesh::object_spans(const Ray& r, SpanList& out) const {
  if (!solid()) return;
  const MeshData& m = *data_;
  // Every crossing along the whole line, sorted; a bounded closed surface is entered and
  // left in turn. thread_local scratch: no allocation per ray once warm.
  thread_local std::vector<std::pair<double, std::uint32_t>> hits;
  hits.clear();
  traverse(m, r.origin, r.direction, -infinity, infinity, [&](std::uint32_t tri, double t1) {
    double t;
    if (crossing(r.origin, r.direction, m.vertex(m.indices[3 * tri]), m.vertex(m.indices[3 * tri + 1]),
                 m.vertex(m.indices[3 * tri + 2]), t))
      hits.emplace_back(t, tri);
    return t1;
  });
  std::sort(hits.begin(), hits.end());
  for (std::size_t i = 0; i + 1 < hits.size(); i += 2)
    out.push_back(Span{SpanEnd{hits[i].first, this, static_cast<std::int32_t>(hits[i].second), false},
                       SpanEnd{hits[i + 1].first, this, static_cast<std::int32_t>(hits[i + 1].second), false}});
}

void MeshData::barycentric(std::size_t t, const Vec3& p, double& wb, double& wc) const {
  const Vec3 a = vertex(indices[3 * t]), b = vertex(indices[3 * t + 1]), c = vertex(indices[3 * t + 2]);
  const Vec3 e1 = b - a, e2 = c - a, w = p - a;
  const double d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2);
  const double d20 = dot(w, e1), d21 = dot(w, e2);
  const double den = d00 * d11 - d01 * d01;  // > 0: degenerate triangles were dropped
  wb = (d11 * d20 - d01 * d21) / den;
  wc = (d00 * d21 - d01 * d20) / den;
}

// The corners' uvs interpolated barycentrically (POV-Ray 3.7); (0, 0) without uv_vectors.
bool Mesh::object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const {
  const MeshData& m = *data_;
  uv = {0, 0, 0};
  if (m.uv_indices.empty()) return true;
  const std::size_t t = static_cast<std::size_t>(part);
  double wb, wc;
  m.barycentric(t, p, wb, wc);
  const double w[3] = {1 - wb - wc, wb, wc};
  for (int k = 0; k < 3; ++k) {
    const float* c = &m.uvs[2 * static_cast<std::size_t>(m.uv_indices[3 * t + k])];
    uv.x += w[k] * c[0];
    uv.y += w[k] * c[1];
  }
  return true;
}

// One material for a triangle with one texture; for a texture per vertex, the three with
// the hit's barycentric weights (the renderer shades each and blends the colours).
Shape::PartMaterials Mesh::part_materials(const Ray& ray, const Hit& hit) const {
  const MeshData& m = *data_;
  const std::size_t t = static_cast<std::size_t>(hit.part);
  auto material_of = [&](std::uint32_t slot) {
    return slot == MeshData::own_texture || slot >= texture_materials_.size() ? attributes.material
                                                                               : texture_materials_[slot];
  };
  PartMaterials out;
  if (m.texture_indices.empty()) {
    out.material[0] = attributes.material;
    out.count = 1;
    return out;
  }
  const std::uint32_t* slots = &m.texture_indices[3 * t];
  out.material[0] = material_of(slots[0]);
  out.count = 1;
  if (slots[1] == slots[0] && slots[2] == slots[0]) return out;
  double wb, wc;
  m.barycentric(t, object_ray(ray).at(hit.t), wb, wc);
  // Clamped into the triangle: a hit on an edge may fall a rounding error outside it.
  wb = std::clamp(wb, 0.0, 1.0);
  wc = std::clamp(wc, 0.0, 1.0 - wb);
  out.material[1] = material_of(slots[1]);
  out.material[2] = material_of(slots[2]);
  out.weight[0] = 1 - wb - wc;
  out.weight[1] = wb;
  out.weight[2] = wc;
  out.count = 3;
  return out;
}

}  // namespace solidray
