#include "geometry/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/shape_properties.hpp"
#include "geometry/triangle.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The octahedron |x| + |y| + |z| = 1, its faces wound outward, optionally without one face.
std::shared_ptr<MeshData> octahedron(bool closed, bool skip_one = false) {
  auto m = std::make_shared<MeshData>();
  const Vec3 v[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& p : v) m->add_vertex(p);
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        if (skip_one && sx + sy + sz == 0) continue;
        std::uint32_t a = sx, b = 2 + sy, c = 4 + sz;
        if ((sx + sy + sz) % 2 == 1) std::swap(b, c);  // outward winding
        m->indices.insert(m->indices.end(), {a, b, c});
      }
  if (closed) m->inside_vector = Vec3(0.3, 1, 0.2);
  m->finish();
  return m;
}

// A sphere of n×2n quads split into triangles (open at nothing: poles shared).
std::shared_ptr<MeshData> sphere_mesh(int n, bool closed) {
  auto m = std::make_shared<MeshData>();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double th = M_PI * i / n, ph = M_PI * j / n;
      m->add_vertex({std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)});
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * 2 * n + (j % (2 * n))); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      m->indices.insert(m->indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m->indices.insert(m->indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  if (closed) m->inside_vector = Vec3(0, 0, 1);
  m->finish();
  return m;
}

TEST(Mesh, ClosedOctahedronProperties) {
  const Transform placed = Transform::rotate_degrees({20, 35, 10}).then(Transform::translate({0.5, -1, 2}));
  const Mesh mesh(octahedron(true), placed);
  ASSERT_TRUE(mesh.solid());
  testing::PropertyOptions o;
  o.aim = mesh.bounds();
  o.start_distance = 6;
  o.surface_tolerance = 1e-8;
  testing::check_shape_properties(
      mesh,
      [&](const Vec3& p) {
        const Vec3 q = placed.inverse_point(p);
        return std::abs(q.x) + std::abs(q.y) + std::abs(q.z) - 1;
      },
      o);
}

TEST(Mesh, InsideByParityAlongTheInsideVector) {
  const Mesh mesh(octahedron(true));
  EXPECT_TRUE(mesh.inside({0.1, 0.2, -0.1}));
  EXPECT_FALSE(mesh.inside({0.6, 0.6, 0.1}));
  EXPECT_FALSE(mesh.inside({3, 0, 0}));
  const Mesh inverted(octahedron(true), {}, true);
  EXPECT_FALSE(inverted.inside({0.1, 0.2, -0.1}));
  EXPECT_TRUE(inverted.bounds().lo.x == -inf);
}

TEST(Mesh, OpenMeshIsASurfaceLikeItsTriangles) {
  const Transform placed = Transform::scale({1, 2, 0.5}).then(Transform::translate({0, 1, 0}));
  auto data = octahedron(false, true);
  const Mesh mesh(data, placed);
  EXPECT_FALSE(mesh.inside({0, 1, 0}));
  std::vector<Triangle> triangles;
  for (std::size_t t = 0; t < data->triangle_count(); ++t)
    triangles.emplace_back(data->vertex(data->indices[3 * t]), data->vertex(data->indices[3 * t + 1]),
                           data->vertex(data->indices[3 * t + 2]), placed);
  std::mt19937_64 rng(7);
  int hits = 0;
  SpanList spans;
  for (int i = 0; i < 5000; ++i) {
    const Ray ray{Vec3(0, 1, 0) + 5 * testing::random_unit(rng), testing::random_unit(rng) * 0.1 - Vec3(0, 0, 0)};
    const Ray aimed{ray.origin, (Vec3(0, 1, 0) + 0.8 * testing::random_unit(rng) - ray.origin) * 0.7};
    std::optional<Hit> expected;
    for (const Triangle& t : triangles)
      if (auto h = t.intersect(aimed, 0, expected ? expected->t : inf)) expected = h;
    const auto hit = mesh.intersect(aimed, 0, inf);
    ASSERT_EQ(hit.has_value(), expected.has_value()) << "ray " << i;
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->t, expected->t, 1e-12 * (1 + expected->t));
    const Vec3 n = mesh.normal(aimed, *hit), ne = expected->shape->normal(aimed, *expected);
    EXPECT_NEAR(std::abs(dot(n, ne)), 1, 1e-9);
    spans.clear();
    mesh.spans(aimed, spans);
    EXPECT_TRUE(spans.empty());
  }
  EXPECT_GT(hits, 1000);
}

TEST(Mesh, BvhFindsTheSameNearestHitAsBruteForce) {
  auto data = sphere_mesh(40, false);
  const Mesh mesh(data);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o = 4 * testing::random_unit(rng);
    const Ray ray{o, Vec3(u(rng), u(rng), u(rng)) - o};
    double best = inf;
    for (std::uint32_t t = 0; t < data->triangle_count(); ++t)
      if (auto tt = mesh.triangle_t(ray, t, 0, best)) best = *tt;
    const auto hit = mesh.intersect(ray, 0, inf);
    ASSERT_EQ(hit.has_value(), std::isfinite(best)) << "ray " << i;
    if (hit) {
      ++hits;
      EXPECT_EQ(hit->t, best);
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(Mesh, SmoothNormalsInterpolateAsSmoothTriangles) {
  auto m = std::make_shared<MeshData>();
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), na(0, 0, 1), nb(1, 0, 1), nc(0, 1, 1);
  for (const Vec3& p : {a, b, c}) m->add_vertex(p);
  for (const Vec3& n : {na, nb, nc}) m->normals.insert(m->normals.end(), {float(n.x), float(n.y), float(n.z)});
  m->indices = {0, 1, 2};
  m->normal_indices = {0, 1, 2};
  m->finish();
  const Mesh mesh(m);
  const Triangle t(a, na, b, nb, c, nc);
  const Ray ray{{0.2, 0.3, 2}, {0, 0, -1}};
  const auto hm = mesh.intersect(ray, 0, inf);
  const auto ht = t.intersect(ray, 0, inf);
  ASSERT_TRUE(hm && ht);
  EXPECT_DOUBLE_EQ(hm->t, ht->t);
  const Vec3 n1 = mesh.normal(ray, *hm), n2 = t.normal(ray, *ht);
  EXPECT_NEAR(length(n1 - n2), 0, 1e-12);
}

// Unlike a smooth_triangle, a mesh keeps a triangle whose vertex normals point to both sides
// of it, and each keeps its side (POV-Ray 3.7's trace() gives (1, 0, x) normalised here).
TEST(Mesh, VertexNormalsKeepTheirSide) {
  auto m = std::make_shared<MeshData>();
  for (const Vec3& p : {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0)}) m->add_vertex(p);
  for (const Vec3& n : {Vec3(3, 0, -3), Vec3(1, 0, 1), Vec3(1, 0, 1)})
    m->normals.insert(m->normals.end(), {float(n.x), float(n.y), float(n.z)});
  m->indices = {0, 1, 2};
  m->normal_indices = {0, 1, 2};
  m->finish();
  const Mesh mesh(m);
  EXPECT_TRUE(mesh.attributes.smooth_normals);
  for (double x : {-0.4, 0.0, 0.4}) {
    const Ray ray{{x, -0.5, -5}, {0, 0, 1}};
    const auto hit = mesh.intersect(ray, 0, inf);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(length(mesh.normal(ray, *hit) - normalize(Vec3(1, 0, x))), 0, 1e-7) << x;
  }
}

TEST(Mesh, DropsDegenerateTrianglesAndRejectsBadIndices) {
  MeshData m;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)}) m.add_vertex(p);
  m.indices = {0, 1, 2, 0, 1, 3};
  EXPECT_EQ(m.finish(), 1u);
  EXPECT_EQ(m.triangle_count(), 1u);
  MeshData bad;
  bad.add_vertex({0, 0, 0});
  bad.indices = {0, 0, 5};
  EXPECT_THROW(bad.finish(), std::invalid_argument);
}

TEST(Mesh, ClosedSphereMeshInCsgTermsHasPairedSpans) {
  const Mesh mesh(sphere_mesh(16, true));
  SpanList spans;
  mesh.spans(Ray{{0.1, 0.05, -5}, {0, 0, 1}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].enter.t, 4, 0.05);
  EXPECT_NEAR(spans[0].exit.t, 6, 0.05);
  EXPECT_TRUE(mesh.inside({0, 0, 0}));
  EXPECT_FALSE(mesh.inside({0, 2, 0}));
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

TEST(Mesh, OutsideIsAgainstTheFaceWindingAndNotTurnedByAMirror) {
  auto m = std::make_shared<MeshData>();
  for (const Vec3& p : {Vec3{-1, -1, 0}, Vec3{1, -1, 0}, Vec3{0, 1, 0}}) m->add_vertex(p);
  m->indices = {0, 1, 2};  // (b − a) × (c − a) = +z
  m->finish();
  const Ray ray{{0.01, 0.02, -5}, {0, 0, 1}};
  auto inside = [&](const Mesh& mesh) {
    const auto hit = mesh.intersect(ray, 0, 100);
    EXPECT_TRUE(hit.has_value());
    return hit && seen_from_inside(ray, *hit);
  };
  EXPECT_FALSE(inside(Mesh(m)));
  EXPECT_FALSE(inside(Mesh(m, Transform::scale({-1, 1, 1}))));  // unlike a lone triangle
  EXPECT_TRUE(inside(Mesh(m, Transform{}, true)));              // `inverse` turns it over
}

}  // namespace
}  // namespace solidray
