#include "geometry/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace solidray {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The height of the surface at grid point (X, Z) of cell (i, j): the plane of the cell's
// lower or upper triangle.
double cell_height(const HeightFieldData& d, int i, int j, double X, double Z) {
  const double u = std::clamp(X - i, 0.0, 1.0), v = std::clamp(Z - j, 0.0, 1.0);
  const double h01 = d.at(i, j + 1), h10 = d.at(i + 1, j);
  if (u + v <= 1) {
    const double h00 = d.at(i, j);
    return h00 + u * (h10 - h00) + v * (h01 - h00);
  }
  const double h11 = d.at(i + 1, j + 1);
  return h11 + (1 - u) * (h01 - h11) + (1 - v) * (h10 - h11);
}

// The ray in grid space: X = x·(width − 1), Z = z·(depth − 1), y as it is; t unchanged.
struct GridRay {
  double ox, oy, oz, dx, dy, dz;
  double X(double t) const { return ox + t * dx; }
  double Y(double t) const { return oy + t * dy; }
  double Z(double t) const { return oz + t * dz; }
};

// [lo, hi] ∩ the t where lo_value ≤ origin + t·rate ≤ hi_value (a slab).
bool clip_slab(double origin, double rate, double lo_value, double hi_value, double& lo, double& hi) {
  if (rate == 0) return origin >= lo_value && origin <= hi_value;
  double a = (lo_value - origin) / rate, b = (hi_value - origin) / rate;
  if (a > b) std::swap(a, b);
  lo = std::max(lo, a);
  hi = std::min(hi, b);
  return lo <= hi;
}

// One piece of the ray over one triangle: t from ta to tb, the surface heights ha, hb below
// its ends (linear in between: the triangle is flat).
struct Piece {
  double ta, tb, ha, hb;
  int i, j, triangle;
};

// Walks the triangles under the ray for t in [t0, t1] (finite, inside the grid's column),
// in order, calling visit(const Piece&) until it returns true. Returns whether it stopped.
// Each boundary height is computed once and handed to the next piece (watertightness).
template <typename Visit>
bool walk(const HeightFieldData& d, const GridRay& r, double t0, double t1, Visit&& visit) {
  const int cells_x = d.width - 1, cells_z = d.depth - 1, B = HeightFieldData::kBlock;
  const int step_x = r.dx > 0 ? 1 : -1, step_z = r.dz > 0 ? 1 : -1;
  // The t where the ray meets the grid line X = k (or Z = k): one formula for the cells and
  // the blocks, so block and cell boundaries agree to the last bit.
  auto line_x = [&](int k) { return r.dx != 0 ? (k - r.ox) / r.dx : inf; };
  auto line_z = [&](int k) { return r.dz != 0 ? (k - r.oz) / r.dz : inf; };
  int bi = std::clamp(static_cast<int>(std::floor(r.X(t0) / B)), 0, d.blocks_x - 1);
  int bj = std::clamp(static_cast<int>(std::floor(r.Z(t0) / B)), 0, d.blocks_z - 1);
  double carried_t = std::numeric_limits<double>::quiet_NaN(), carried_h = 0;
  double ta = t0;
  while (true) {
    // The block's exit.
    const double bx = r.dx != 0 ? line_x(std::min((bi + (step_x > 0)) * B, cells_x)) : inf;
    const double bz = r.dz != 0 ? line_z(std::min((bj + (step_z > 0)) * B, cells_z)) : inf;
    const double tb = std::max(ta, std::min({bx, bz, t1}));
    const std::size_t block = static_cast<std::size_t>(bj) * d.blocks_x + bi;
    const double ya = r.Y(ta), yb = r.Y(tb);
    // Above the block's highest top or below its lowest one all the way: no crossing.
    const double margin = 1e-9 * (1 + std::abs(d.highest_top));
    const bool skip = std::min(ya, yb) > d.block_high[block] + margin || std::max(ya, yb) < d.block_low[block] - margin;
    if (!skip) {
      const int i_lo = bi * B, i_hi = std::min(i_lo + B, cells_x) - 1;
      const int j_lo = bj * B, j_hi = std::min(j_lo + B, cells_z) - 1;
      int i = std::clamp(static_cast<int>(std::floor(r.X(ta))), i_lo, i_hi);
      int j = std::clamp(static_cast<int>(std::floor(r.Z(ta))), j_lo, j_hi);
      double ca = ta;
      double ha = ca == carried_t ? carried_h : cell_height(d, i, j, r.X(ca), r.Z(ca));
      while (true) {
        const double cx = r.dx != 0 ? line_x(i + (step_x > 0)) : inf;
        const double cz = r.dz != 0 ? line_z(j + (step_z > 0)) : inf;
        const double cb = std::max(ca, std::min({cx, cz, tb}));
        const double hb = cell_height(d, i, j, r.X(cb), r.Z(cb));
        // The diagonal u + v = 1 of this cell, where the ray passes between its triangles.
        const double rate = r.dx + r.dz;
        const double td = rate != 0 ? (i + j + 1 - r.ox - r.oz) / rate : inf;
        auto triangle_of = [&](double s0, double s1) {
          const double s = 0.5 * (s0 + s1);
          return (r.X(s) - i) + (r.Z(s) - j) <= 1 ? 0 : 1;
        };
        if (td > ca && td < cb) {
          const double hd = cell_height(d, i, j, r.X(td), r.Z(td));
          if (visit(Piece{ca, td, ha, hd, i, j, triangle_of(ca, td)})) return true;
          if (visit(Piece{td, cb, hd, hb, i, j, triangle_of(td, cb)})) return true;
        } else if (visit(Piece{ca, cb, ha, hb, i, j, triangle_of(ca, cb)})) {
          return true;
        }
        carried_t = cb;
        carried_h = hb;
        if (cb >= tb) break;
        // Step to the next cell; through a corner both indices change.
        if (cx <= cb) i += step_x;
        if (cz <= cb) j += step_z;
        if (i < i_lo || i > i_hi || j < j_lo || j > j_hi) break;
        ca = cb;
        ha = hb;
      }
    }
    if (tb >= t1) return false;
    if (bx <= tb) bi += step_x;
    if (bz <= tb) bj += step_z;
    if (bi < 0 || bi >= d.blocks_x || bj < 0 || bj >= d.blocks_z) return false;
    ta = tb;
  }
}

// The range of t for which the ray is over the grid (the column X ∈ [0, width − 1],
// Z ∈ [0, depth − 1]; infinite for a vertical ray). False when empty.
bool column_range(const HeightFieldData& d, const GridRay& r, double& c0, double& c1) {
  c0 = -inf;
  c1 = inf;
  return clip_slab(r.ox, r.dx, 0, d.width - 1, c0, c1) && clip_slab(r.oz, r.dz, 0, d.depth - 1, c0, c1);
}

}  // namespace

std::shared_ptr<const HeightFieldData> HeightFieldData::from_samples(int width, int depth,
                                                                     const std::vector<std::uint16_t>& samples,
                                                                     bool smooth, double water_level) {
  if (width < 2 || depth < 2)
    throw InputError("a height field needs at least 2 × 2 samples, not " + std::to_string(width) + " × " +
                     std::to_string(depth));
  if (static_cast<double>(width - 1) * (depth - 1) > (1 << 30))
    throw InputError("a height field of more than 2^30 cells is not supported");
  auto d = std::make_shared<HeightFieldData>();
  d->width = width;
  d->depth = depth;
  d->smooth = smooth;
  d->water_level = water_level;
  d->heights.resize(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) d->heights[k] = samples[k] / 65536.0;
  d->lowest_height = *std::min_element(d->heights.begin(), d->heights.end());
  d->highest_height = *std::max_element(d->heights.begin(), d->heights.end());
  d->lowest_top = std::max(d->lowest_height, water_level);
  d->highest_top = std::max(d->highest_height, water_level);
  d->blocks_x = (width - 2) / kBlock + 1;
  d->blocks_z = (depth - 2) / kBlock + 1;
  d->block_low.assign(static_cast<std::size_t>(d->blocks_x) * d->blocks_z, inf);
  d->block_high.assign(d->block_low.size(), -inf);
  for (int bj = 0; bj < d->blocks_z; ++bj)
    for (int bi = 0; bi < d->blocks_x; ++bi) {
      double lo = inf, hi = -inf;
      // The block's cells and the corners they share with the next blocks.
      for (int j = bj * kBlock; j <= std::min((bj + 1) * kBlock, depth - 1); ++j)
        for (int i = bi * kBlock; i <= std::min((bi + 1) * kBlock, width - 1); ++i) {
          const double top = std::max(d->at(i, j), water_level);
          lo = std::min(lo, top);
          hi = std::max(hi, top);
        }
      d->block_low[static_cast<std::size_t>(bj) * d->blocks_x + bi] = lo;
      d->block_high[static_cast<std::size_t>(bj) * d->blocks_x + bi] = hi;
    }
  if (smooth) {
    d->normals.resize(3 * d->heights.size());
    auto grid_point = [&](int i, int j) { return Vec3(i, samples[static_cast<std::size_t>(j) * width + i], j); };
    const int nx[4] = {1, 0, -1, 0}, nz[4] = {0, 1, 0, -1};
    for (int j = 0; j < depth; ++j)
      for (int i = 0; i < width; ++i) {
        const Vec3 c = grid_point(i, j);
        Vec3 sum(0, 0, 0);
        for (int k = 0; k < 4; ++k) {
          const int ia = i + nx[k], ja = j + nz[k], ib = i + nx[(k + 1) % 4], jb = j + nz[(k + 1) % 4];
          if (ia < 0 || ia >= width || ja < 0 || ja >= depth || ib < 0 || ib >= width || jb < 0 || jb >= depth) continue;
          sum += normalize(cross(grid_point(ib, jb) - c, grid_point(ia, ja) - c));
        }
        const Vec3 n = normalize(sum);
        // POV-Ray keeps these as 16-bit integers; then into object space (the inverse
        // transpose of the scale <1/(width−1), 1/65536, 1/(depth−1)>).
        const Vec3 q(std::trunc(32767 * n.x), std::trunc(32767 * n.y), std::trunc(32767 * n.z));
        const Vec3 object = normalize(Vec3(q.x * (width - 1), q.y * 65536, q.z * (depth - 1)));
        float* out = &d->normals[3 * (static_cast<std::size_t>(j) * width + i)];
        out[0] = static_cast<float>(object.x);
        out[1] = static_cast<float>(object.y);
        out[2] = static_cast<float>(object.z);
      }
  }
  return d;
}

HeightField::HeightField(std::shared_ptr<const HeightFieldData> data, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), data_(std::move(data)) {
  attributes.smooth_normals = data_->smooth;
  // Only the surface above the water can be hit.
  if (data_->highest_height >= data_->water_level) {
    object_bounds_.grow(Vec3(0, std::max(data_->lowest_height, data_->water_level), 0));
    object_bounds_.grow(Vec3(1, data_->highest_height, 1));
  }
}

Bounds3 HeightField::bounds() const {
  return object_bounds_.empty() ? object_bounds_ : world_from_object().bounds(object_bounds_);
}

double HeightField::surface_height(double x, double z) const {
  const HeightFieldData& d = *data_;
  const double X = std::clamp(x, 0.0, 1.0) * (d.width - 1), Z = std::clamp(z, 0.0, 1.0) * (d.depth - 1);
  const int i = std::min(static_cast<int>(X), d.width - 2), j = std::min(static_cast<int>(Z), d.depth - 2);
  return cell_height(d, i, j, X, Z);
}

bool HeightField::object_inside(const Vec3& p) const {
  if (!(p.x >= 0 && p.x <= 1 && p.z >= 0 && p.z <= 1)) return false;
  return p.y < std::max(surface_height(p.x, p.z), data_->water_level);
}

std::optional<Hit> HeightField::intersect(const Ray& ray, double t_min, double t_max) const {
  const HeightFieldData& d = *data_;
  const Ray o = object_ray(ray);
  const GridRay r{o.origin.x * (d.width - 1), o.origin.y, o.origin.z * (d.depth - 1),
                  o.direction.x * (d.width - 1), o.direction.y, o.direction.z * (d.depth - 1)};
  double t0, t1;
  if (!column_range(d, r, t0, t1)) return std::nullopt;
  // Only where the ray is between the lowest and highest surface point above the water.
  // (with a margin, so that rounding of the band's ends never cuts off a crossing at a peak).
  const double margin = 1e-9 * (1 + std::abs(d.highest_top));
  if (!clip_slab(r.oy, r.dy, std::max(d.lowest_height, d.water_level) - margin, d.highest_height + margin, t0, t1))
    return std::nullopt;
  t0 = std::max(t0, t_min);
  t1 = std::min(t1, t_max);
  // Empty, or unbounded (a zero or vertical-and-level direction meets no surface).
  if (!(t0 <= t1) || !std::isfinite(t0) || !std::isfinite(t1)) return std::nullopt;
  std::optional<Hit> hit;
  walk(d, r, t0, t1, [&](const Piece& p) {
    const double sa = r.Y(p.ta) - p.ha, sb = r.Y(p.tb) - p.hb;
    if ((sa > 0) == (sb > 0)) return false;
    const double t = sa == sb ? p.ta : p.ta + (p.tb - p.ta) * (sa / (sa - sb));
    if (!(t > t_min && t < t_max) || r.Y(t) < d.water_level) return false;
    hit = Hit{t, this, 2 * (p.j * (d.width - 1) + p.i) + p.triangle};
    return true;
  });
  return hit;
}

void HeightField::object_spans(const Ray& object_ray, SpanList& out) const {
  const HeightFieldData& d = *data_;
  const Ray& o = object_ray;
  const GridRay r{o.origin.x * (d.width - 1), o.origin.y, o.origin.z * (d.depth - 1),
                  o.direction.x * (d.width - 1), o.direction.y, o.direction.z * (d.depth - 1)};
  double c0, c1;
  if (!column_range(d, r, c0, c1)) return;
  // Between the lowest and the highest top the walk finds the crossings; below it the ray is
  // inside, above it outside.
  double t0 = c0, t1 = c1;
  const double below = d.lowest_top - 1e-9 * (1 + std::abs(d.lowest_top));
  const double above = d.highest_top + 1e-9 * (1 + std::abs(d.highest_top));
  const SpanEnd wall_in{c0, this, -1}, wall_out{c1, this, -1};
  if (!clip_slab(r.oy, r.dy, below, above, t0, t1)) {
    // Over the grid the ray stays below the lowest top (inside all along) or above the
    // highest one (outside).
    const double y = r.dy == 0 ? r.oy : r.Y(0.5 * (c0 + c1));
    if (y < below) out.push_back({wall_in, wall_out});
    return;
  }
  if (!std::isfinite(t0) || !std::isfinite(t1)) return;  // a zero direction
  // The state at t0 is that of the first piece's start: at the column's wall, or at the edge
  // of the band, where it is the state since the wall (below the band is inside, above it
  // outside). Every crossing then toggles it; a span still open at t1 lasts to the wall.
  const double w = d.water_level;
  bool in;
  {
    const double X = r.X(t0), Z = r.Z(t0);
    const int i = std::clamp(static_cast<int>(std::floor(X)), 0, d.width - 2);
    const int j = std::clamp(static_cast<int>(std::floor(Z)), 0, d.depth - 2);
    const double y = r.Y(t0);
    in = !(y > cell_height(d, i, j, X, Z) && y > w);
  }
  SpanEnd entered = wall_in;
  auto toggle = [&](double t, std::int32_t part) {
    if (!in) {
      entered = SpanEnd{t, this, part};
      in = true;
    } else {
      out.push_back({entered, SpanEnd{t, this, part}});
      in = false;
    }
  };
  walk(d, r, t0, t1, [&](const Piece& p) {
    const double ya = r.Y(p.ta), yb = r.Y(p.tb);
    // The first piece decides the state at t0 with the very height the walk goes on from
    // (the same as above but for rounding where t0 lies on the surface). Blocks the walk
    // skips keep the state: they lie wholly above or below the ray.
    if (p.ta == t0) in = !(ya > p.ha && ya > w);
    const double sa = ya - p.ha, sb = yb - p.hb;
    // The candidates: where the ray meets the surface (a crossing of the solid's top if the
    // surface is above the water there) and where it meets the water plane (one if the
    // surface is below the water there). min(y − h, y − w) is concave, so 0, 1 or 2.
    double ts = inf, tw = inf;
    std::int32_t part = 2 * (p.j * (d.width - 1) + p.i) + p.triangle;
    if ((sa > 0) != (sb > 0)) {
      const double t = sa == sb ? p.ta : p.ta + (p.tb - p.ta) * (sa / (sa - sb));
      if (r.Y(t) >= w) ts = t;
    }
    if ((ya > w) != (yb > w)) {
      const double t = std::clamp((w - r.oy) / r.dy, p.ta, p.tb);
      const double s = p.tb > p.ta ? sa + (sb - sa) * ((t - p.ta) / (p.tb - p.ta)) : sa;
      if (s > 0) tw = t;
    }
    if (ts <= tw) {
      if (ts < inf) toggle(ts, part);
      if (tw < inf) toggle(tw, -1);
    } else {
      toggle(tw, -1);
      if (ts < inf) toggle(ts, part);
    }
    return false;
  });
  if (in) out.push_back({entered, wall_out});
}

Vec3 HeightField::object_normal(const Vec3& p, std::int32_t part) const {
  const HeightFieldData& d = *data_;
  const int cells_x = d.width - 1;
  const int cell = part >> 1, i = cell % cells_x, j = cell / cells_x;
  if (d.smooth) {
    // Bilinear in the cell (not barycentric in the triangle: POV-Ray's choice).
    const double u = std::clamp(p.x * (d.width - 1) - i, 0.0, 1.0), v = std::clamp(p.z * (d.depth - 1) - j, 0.0, 1.0);
    auto n = [&](int a, int b) {
      const float* f = &d.normals[3 * (static_cast<std::size_t>(b) * d.width + a)];
      return Vec3(f[0], f[1], f[2]);
    };
    const Vec3 blend = (1 - u) * (1 - v) * n(i, j) + u * (1 - v) * n(i + 1, j) + (1 - u) * v * n(i, j + 1) + u * v * n(i + 1, j + 1);
    if (length_squared(blend) > 0) return blend;
  }
  // The triangle's plane y = h(X, Z): the gradient of y − h in object space.
  double dh_dx, dh_dz;
  if ((part & 1) == 0) {
    dh_dx = d.at(i + 1, j) - d.at(i, j);
    dh_dz = d.at(i, j + 1) - d.at(i, j);
  } else {
    dh_dx = d.at(i + 1, j + 1) - d.at(i, j + 1);
    dh_dz = d.at(i + 1, j + 1) - d.at(i + 1, j);
  }
  return {-dh_dx * (d.width - 1), 1, -dh_dz * (d.depth - 1)};
}

}  // namespace solidray
