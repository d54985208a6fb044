#include "scene/mesh_camera.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

namespace {
// POV-Ray's EPSILON, below which a max_distance means no limit and a direction z counts as
// not negative.
constexpr double pov_epsilon = 1e-10;
// How far outside a uv triangle (in barycentric weight) a point still counts as on its edge:
// POV-Ray takes points on the edges (a pixel on a diagonal finds the face).
constexpr double edge_tolerance = 1e-9;

Vec3 corner(const MeshData& m, std::size_t t, int k) { return m.vertex(m.indices[3 * t + std::size_t(k)]); }

// POV-Ray's outside of triangle t in the mesh's space: −(b − a) × (c − a).
Vec3 outside_normal(const MeshData& m, std::size_t t) {
  const Vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
  return -cross(b - a, c - a);
}
}  // namespace

MeshCamera::MeshCamera(const Settings& settings, const std::vector<Placed>& meshes)
    : distribution_(settings.distribution),
      max_distance_(settings.max_distance > pov_epsilon ? settings.max_distance : 0),
      offset_(settings.offset),
      sign_(settings.reversed ? -1.0 : 1.0) {
  // Distribution 0 averages one ray per mesh; POV-Ray 3.7 draws one ray per pixel for the
  // others (camera.hpp's note on distribution 1).
  rays_per_pixel_ = distribution_ == 0 ? std::max(1, settings.rays_per_pixel) : 1;
  if (distribution_ != 3) {
    // Each face's ray: from its centroid moved offset along N, along ±N.
    face_rays_.resize(distribution_ == 1 ? 1 : meshes.size());
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const MeshData& m = *meshes[k].data;
      const Transform& world = meshes[k].world_from_object;
      std::vector<Ray>& rays = face_rays_[distribution_ == 1 ? 0 : k];
      rays.reserve(rays.size() + m.triangle_count());
      for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const Vec3 n = normalize(world.normal(outside_normal(m, t)));
        const Vec3 centroid = world.point((corner(m, t, 0) + corner(m, t, 1) + corner(m, t, 2)) / 3.0);
        rays.push_back(Ray{centroid + offset_ * n, sign_ * n});
      }
    }
    for (const std::vector<Ray>& rays : face_rays_)
      if (!rays.empty()) {
        first_origin_ = rays.front().origin;
        break;
      }
    return;
  }

  // Distribution 3: the first mesh's faces that have a uv triangle of some area.
  if (meshes.empty()) return;
  const MeshData& m = *meshes.front().data;
  const Transform& world = meshes.front().world_from_object;
  if (m.uvs.empty() || m.uv_indices.size() != m.indices.size()) return;
  const bool has_normals = !m.normal_indices.empty();
  double lo_u = INFINITY, lo_v = INFINITY, hi_u = -INFINITY, hi_v = -INFINITY;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    UvFace f;
    const auto uv = [&](int k, double& u, double& v) {
      const std::size_t i = m.uv_indices[3 * t + std::size_t(k)];
      u = m.uvs[2 * i];
      v = m.uvs[2 * i + 1];
    };
    uv(0, f.ua, f.va);
    uv(1, f.ub, f.vb);
    uv(2, f.uc, f.vc);
    const double det = (f.ub - f.ua) * (f.vc - f.va) - (f.vb - f.va) * (f.uc - f.ua);
    if (!(det != 0) || !std::isfinite(det)) continue;  // no uv point lies in it
    f.a = world.point(corner(m, t, 0));
    f.b = world.point(corner(m, t, 1));
    f.c = world.point(corner(m, t, 2));
    const Vec3 n_object = outside_normal(m, t);
    f.normal = normalize(world.normal(n_object));
    if (settings.smooth && has_normals && m.normal_indices[3 * t] != MeshData::flat) {
      // As a smooth triangle's: unit vertex normals (a zero one: the face's), mixed by the
      // weights. The inverse transpose is linear, so carrying each and mixing is carrying
      // the mix.
      const Vec3 unit_face = normalize(n_object);
      const auto vertex_normal = [&](int k) {
        const Vec3 vn = m.normal_at(m.normal_indices[3 * t + std::size_t(k)]);
        return world.normal(length_squared(vn) > 0 ? normalize(vn) : unit_face);
      };
      f.na = vertex_normal(0);
      f.nb = vertex_normal(1);
      f.nc = vertex_normal(2);
      f.smooth = true;
    }
    lo_u = std::min({lo_u, f.ua, f.ub, f.uc});
    hi_u = std::max({hi_u, f.ua, f.ub, f.uc});
    lo_v = std::min({lo_v, f.va, f.vb, f.vc});
    hi_v = std::max({hi_v, f.va, f.vb, f.vc});
    uv_faces_.push_back(f);
  }
  if (uv_faces_.empty()) return;
  first_origin_ = (uv_faces_.front().a + uv_faces_.front().b + uv_faces_.front().c) / 3.0;

  // About one face per cell for a uv map that covers its bounds evenly.
  uv_cells_ = std::clamp(int(std::ceil(std::sqrt(double(uv_faces_.size())))), 1, 1024);
  uv_lo_u_ = lo_u;
  uv_lo_v_ = lo_v;
  uv_cell_u_ = hi_u > lo_u ? (hi_u - lo_u) / uv_cells_ : 1;
  uv_cell_v_ = hi_v > lo_v ? (hi_v - lo_v) / uv_cells_ : 1;
  const auto cell_of = [&](double x, double lo, double size) {
    return std::clamp(int(std::floor((x - lo) / size)), 0, uv_cells_ - 1);
  };
  const std::size_t cells = std::size_t(uv_cells_) * std::size_t(uv_cells_);
  std::vector<std::uint32_t> count(cells + 1, 0);
  // Each face is listed in the cells its uv box touches: twice over, counting then filling.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      cell_start_.assign(cells + 1, 0);
      for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] = cell_start_[c] + count[c];
      cell_faces_.resize(cell_start_[cells]);
      std::fill(count.begin(), count.end(), 0);
    }
    for (std::size_t i = 0; i < uv_faces_.size(); ++i) {
      const UvFace& f = uv_faces_[i];
      const int u0 = cell_of(std::min({f.ua, f.ub, f.uc}) - edge_tolerance, uv_lo_u_, uv_cell_u_);
      const int u1 = cell_of(std::max({f.ua, f.ub, f.uc}) + edge_tolerance, uv_lo_u_, uv_cell_u_);
      const int v0 = cell_of(std::min({f.va, f.vb, f.vc}) - edge_tolerance, uv_lo_v_, uv_cell_v_);
      const int v1 = cell_of(std::max({f.va, f.vb, f.vc}) + edge_tolerance, uv_lo_v_, uv_cell_v_);
      for (int cv = v0; cv <= v1; ++cv)
        for (int cu = u0; cu <= u1; ++cu) {
          const std::size_t c = std::size_t(cv) * std::size_t(uv_cells_) + std::size_t(cu);
          if (pass == 1) cell_faces_[cell_start_[c] + count[c]] = std::uint32_t(i);
          ++count[c];
        }
    }
  }
}

bool MeshCamera::ray(int k, double px, double py, int width, int height, Ray& out) const {
  if (distribution_ == 3) {
    // POV-Ray's uv point of the pixel, with its clamps of the right column and the top row.
    const double x = std::min(px - 0.5, width - 1.5), y = std::max(py - 0.5, 0.5);
    return uv_ray(x / width, 1 - y / height, out);
  }
  const int column = std::clamp(int(std::floor(px)), 0, width - 1);
  const int row = std::clamp(int(std::floor(py)) - 1, 0, height - 1);
  const std::vector<Ray>* rays;
  std::size_t face;
  if (distribution_ == 2) {
    const int n = int(face_rays_.size());
    const int mesh = std::clamp(int(std::floor(px * n / width)), 0, n - 1);
    rays = &face_rays_[std::size_t(mesh)];
    face = std::size_t(row) * std::size_t(width / n) + std::size_t(column);
  } else {
    rays = &face_rays_[distribution_ == 0 ? std::size_t(k) : 0];
    face = std::size_t(row) * std::size_t(width) + std::size_t(column);
  }
  if (face >= rays->size()) return false;
  out = (*rays)[face];
  return true;
}

bool MeshCamera::uv_ray(double u, double v, Ray& out) const {
  if (uv_faces_.empty()) return false;
  const double fu = (u - uv_lo_u_) / uv_cell_u_, fv = (v - uv_lo_v_) / uv_cell_v_;
  const double margin = edge_tolerance / std::min(uv_cell_u_, uv_cell_v_);
  if (!(fu >= -margin && fv >= -margin && fu <= uv_cells_ + margin && fv <= uv_cells_ + margin)) return false;
  const std::size_t cu = std::size_t(std::clamp(int(fu), 0, uv_cells_ - 1));
  const std::size_t cv = std::size_t(std::clamp(int(fv), 0, uv_cells_ - 1));
  const std::size_t c = cv * std::size_t(uv_cells_) + cu;
  for (std::uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
    const UvFace& f = uv_faces_[cell_faces_[i]];
    // (u, v) = a + s·(b − a) + t·(c − a) in uv: Cramer's rule for s and t.
    const double e1u = f.ub - f.ua, e1v = f.vb - f.va, e2u = f.uc - f.ua, e2v = f.vc - f.va;
    const double du = u - f.ua, dv = v - f.va;
    const double det = e1u * e2v - e1v * e2u;
    const double s = (du * e2v - dv * e2u) / det, t = (e1u * dv - e1v * du) / det;
    if (s < -edge_tolerance || t < -edge_tolerance || s + t > 1 + edge_tolerance) continue;
    const double r = 1 - s - t;
    const Vec3 p = r * f.a + s * f.b + t * f.c;
    Vec3 n = f.normal;
    if (f.smooth) {
      const Vec3 mix = r * f.na + s * f.nb + t * f.nc;
      if (length_squared(mix) > 0) n = normalize(mix);
    }
    out = Ray{p + offset_ * n, sign_ * n};
    return true;
  }
  return false;
}

}  // namespace solidray
