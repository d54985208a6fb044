// Cost of one nearest-hit query per ray for each analytic primitive (a hit set aimed at the
// shape and a miss set that passes close by), and of the polynomial root solvers.
// Run: build/bench/solidray-microbench --benchmark_filter='Box|Disc|Cylinder|Cone|Quadric|Torus|Superellipsoid|Blob|Sor|SphereSweep|Ovus|Lemon|Prism|Text|Lathe|Polygon|HeightField|Isosurface|Julia|Poly|Triangle|Patch|Solve|FirstQuartic'
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/polynomial_roots.hpp"
#include "geometry/bicubic_patch.hpp"
#include "geometry/blob.hpp"
#include "geometry/isosurface.hpp"
#include "geometry/julia_fractal.hpp"
#include "geometry/height_field.hpp"
#include "geometry/lathe.hpp"
#include "geometry/polygon.hpp"
#include "geometry/prism.hpp"
#include "geometry/lemon.hpp"
#include "geometry/ovus.hpp"
#include "geometry/sor.hpp"
#include "geometry/sphere_sweep.hpp"
#include "geometry/text.hpp"
#include "geometry/box.hpp"
#include "geometry/cone.hpp"
#include "geometry/cylinder.hpp"
#include "geometry/disc.hpp"
#include "geometry/nurbs_patch.hpp"
#include "geometry/poly.hpp"
#include "geometry/quadric.hpp"
#include "geometry/superellipsoid.hpp"
#include "geometry/torus.hpp"
#include "geometry/triangle.hpp"
#include "scene/truetype.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t kRays = 1024;

// Camera-like rays from (0, 0, −10) towards target ± spread in x and y.
std::vector<Ray> camera_rays(const Vec3& target, double spread) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Ray> rays;
  const Vec3 eye{0, 0, -10};
  for (std::size_t i = 0; i < kRays; ++i) rays.push_back({eye, normalize(target + Vec3(u(rng), u(rng), 0) - eye)});
  return rays;
}

// Reports the fraction of rays that hit as a counter, so a "hit" benchmark that mostly
// misses (or the reverse) shows.
void run(benchmark::State& state, const Shape& shape, const std::vector<Ray>& rays) {
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto hit = shape.intersect(rays[i++ & (kRays - 1)], 0, inf);
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(i, 1));
}

const Transform kTilt = Transform::rotate_degrees({20, 30, 10});

void BM_BoxHit(benchmark::State& state) {
  const Box b({-1, -1, -1}, {1, 1, 1}, kTilt);
  run(state, b, camera_rays({0, 0, 0}, 0.6));
}
BENCHMARK(BM_BoxHit);

void BM_BoxMiss(benchmark::State& state) {
  const Box b({-1, -1, -1}, {1, 1, 1}, kTilt);
  run(state, b, camera_rays({2.5, 2.5, 0}, 0.3));
}
BENCHMARK(BM_BoxMiss);

void BM_DiscHit(benchmark::State& state) {
  const Disc d({0, 0, 0}, {0.2, 0.3, -1}, 1, 0.2);
  run(state, d, camera_rays({0, 0.6, 0}, 0.3));
}
BENCHMARK(BM_DiscHit);

void BM_DiscMiss(benchmark::State& state) {
  const Disc d({0, 0, 0}, {0.2, 0.3, -1}, 1, 0.2);
  run(state, d, camera_rays({1.8, 0, 0}, 0.3));
}
BENCHMARK(BM_DiscMiss);

void BM_CylinderHit(benchmark::State& state) {
  const Cylinder c({0, -1, 0}, {0.3, 1, 0.2}, 0.7);
  run(state, c, camera_rays({0, 0, 0}, 0.5));
}
BENCHMARK(BM_CylinderHit);

void BM_CylinderMiss(benchmark::State& state) {
  const Cylinder c({0, -1, 0}, {0.3, 1, 0.2}, 0.7);
  run(state, c, camera_rays({2, 0, 0}, 0.3));
}
BENCHMARK(BM_CylinderMiss);

void BM_ConeHit(benchmark::State& state) {
  const Cone c({0, -1, 0}, 1, {0.3, 1, 0.2}, 0.3);
  run(state, c, camera_rays({0, 0, 0}, 0.5));
}
BENCHMARK(BM_ConeHit);

void BM_ConeMiss(benchmark::State& state) {
  const Cone c({0, -1, 0}, 1, {0.3, 1, 0.2}, 0.3);
  run(state, c, camera_rays({2, 0.8, 0}, 0.3));
}
BENCHMARK(BM_ConeMiss);

void BM_QuadricHit(benchmark::State& state) {
  const Quadric q({1, 2, 0.5}, {0.2, 0, 0.1}, {0, 0, 0}, -1, kTilt);  // an ellipsoid
  run(state, q, camera_rays({0, 0, 0}, 0.5));
}
BENCHMARK(BM_QuadricHit);

void BM_QuadricMiss(benchmark::State& state) {
  const Quadric q({1, 2, 0.5}, {0.2, 0, 0.1}, {0, 0, 0}, -1, kTilt);
  run(state, q, camera_rays({3, 3, 0}, 0.3));
}
BENCHMARK(BM_QuadricMiss);

// The torus faces the camera (rotated 90° about x) so that rays can pass through its hole.
const Transform kFacing = Transform::rotate_degrees({90, 0, 0}).then(Transform::rotate_degrees({10, 20, 0}));

void BM_TorusHit(benchmark::State& state) {
  const Torus t(1, 0.35, false, kFacing);
  run(state, t, camera_rays({1, 0, 0}, 0.25));
}
BENCHMARK(BM_TorusHit);

// Seen nearly edge-on (as many of bench/scenes/tori.pov's tori are): long shallow chords
// through the slab, where the quartic's inflection points split the search.
void BM_TorusHitEdgeOn(benchmark::State& state) {
  const Torus t(1, 0.35, false, Transform::rotate_degrees({10, 20, 0}));
  run(state, t, camera_rays({0.6, 0, 0}, 0.3));
}
BENCHMARK(BM_TorusHitEdgeOn);

// Shadow-like queries: from points on the tube outwards (t_min > 0); a few (about 7 %)
// cross the torus again, the rest leave its bounds after the search.
void BM_TorusShadow(benchmark::State& state) {
  const Torus t(1, 0.35, false, kFacing);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 2 * std::numbers::pi), v(-1, 1);
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < kRays; ++i) {
    const double phi = u(rng), theta = u(rng);
    const Vec3 radial(std::cos(phi), 0, std::sin(phi));
    const Vec3 n = std::cos(theta) * radial + Vec3(0, std::sin(theta), 0);
    Vec3 d = normalize(Vec3(v(rng), v(rng), v(rng)));
    if (dot(d, n) < 0) d = -d;
    const Vec3 p = radial + 0.35 * n;  // object space; the rays are moved to world space below
    rays.push_back({kFacing.point(p), kFacing.vector(d)});
  }
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto hit = t.intersect(rays[i++ & (kRays - 1)], 1e-9, inf);
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(i, 1));
}
BENCHMARK(BM_TorusShadow);

void BM_TorusMissThroughTheHole(benchmark::State& state) {
  const Torus t(1, 0.35, false, kFacing);  // inside the bounds: the quartic is solved
  run(state, t, camera_rays({0, 0, 0}, 0.2));
}
BENCHMARK(BM_TorusMissThroughTheHole);

void BM_TorusMissOutside(benchmark::State& state) {
  const Torus t(1, 0.35, false, kFacing);  // rejected by the bounding sphere
  run(state, t, camera_rays({2, 2, 0}, 0.3));
}
BENCHMARK(BM_TorusMissOutside);

// A rounded box (convex: Newton from both ends of the chord), a miss that passes its
// rounded corner inside the bounding cube, and a pinched star (sampled pieces).
void BM_SuperellipsoidHit(benchmark::State& state) {
  const Superellipsoid s(0.25, 0.25, kTilt);
  run(state, s, camera_rays({0, 0, 0}, 0.6));
}
BENCHMARK(BM_SuperellipsoidHit);

void BM_SuperellipsoidMissAtTheCorner(benchmark::State& state) {
  const Superellipsoid s(0.6, 0.6);
  run(state, s, camera_rays({0.92, 0.92, 0}, 0.02));
}
BENCHMARK(BM_SuperellipsoidMissAtTheCorner);

void BM_SuperellipsoidStarHit(benchmark::State& state) {
  const Superellipsoid s(3, 2.5, kTilt);
  run(state, s, camera_rays({0, 0, 0}, 0.5));
}
BENCHMARK(BM_SuperellipsoidStarHit);

// The shapes whose crossings come from polynomial roots or a Lipschitz search, hit and miss.
Blob three_balls() {
  std::vector<Blob::Component> parts(3);
  for (int i = 0; i < 3; ++i) {
    parts[i].a = Vec3(0.6 * (i - 1), 0.2 * i, 0);
    parts[i].radius = 0.9;
  }
  return Blob(parts, 0.5, false, kTilt);
}
void BM_BlobHit(benchmark::State& state) { run(state, three_balls(), camera_rays({0, 0.2, 0}, 0.5)); }
BENCHMARK(BM_BlobHit);
void BM_BlobMiss(benchmark::State& state) { run(state, three_balls(), camera_rays({2.2, 2.2, 0}, 0.3)); }
BENCHMARK(BM_BlobMiss);

Sor vase() { return Sor({{0.2, -1.5}, {0.6, -1}, {0.9, -0.3}, {0.4, 0.5}, {0.7, 1}, {0.3, 1.8}}, false, false, kTilt); }
void BM_SorHit(benchmark::State& state) { run(state, vase(), camera_rays({0, 0, 0}, 0.5)); }
BENCHMARK(BM_SorHit);
void BM_SorMiss(benchmark::State& state) { run(state, vase(), camera_rays({2.5, 2.5, 0}, 0.3)); }
BENCHMARK(BM_SorMiss);

// Sphere sweeps of 4 segments in a 2 × 2 region: straight segments (quadratics) and cubic ones
// (a degree-6 and a degree-10 Sturm solve per segment the ray comes near).
const std::vector<SphereSweep::Sphere> kSweepSpheres = {{{-1.5, -0.5, 0}, 0.25}, {{-0.8, 0.7, 0.3}, 0.35}, {{0, -0.6, -0.2}, 0.2},
                                                       {{0.8, 0.6, 0.2}, 0.4},  {{1.5, -0.4, 0}, 0.25},  {{1.8, 0.8, 0}, 0.2},
                                                       {{1.2, 1.5, 0}, 0.15}};
SphereSweep linear_sweep() { return SphereSweep(SphereSweep::Kind::linear_spline, {kSweepSpheres.begin(), kSweepSpheres.begin() + 5}, kTilt); }
SphereSweep cubic_sweep() { return SphereSweep(SphereSweep::Kind::cubic_spline, {kSweepSpheres.begin(), kSweepSpheres.begin() + 7}, kTilt); }
void BM_SphereSweepLinearHit(benchmark::State& state) { run(state, linear_sweep(), camera_rays({0, 0, 0}, 0.3)); }
BENCHMARK(BM_SphereSweepLinearHit);
void BM_SphereSweepLinearMiss(benchmark::State& state) { run(state, linear_sweep(), camera_rays({2.5, 2.5, 0}, 0.3)); }
BENCHMARK(BM_SphereSweepLinearMiss);
void BM_SphereSweepCubicHit(benchmark::State& state) { run(state, cubic_sweep(), camera_rays({0, 0, 0}, 0.3)); }
BENCHMARK(BM_SphereSweepCubicHit);
void BM_SphereSweepCubicMiss(benchmark::State& state) { run(state, cubic_sweep(), camera_rays({2.5, 2.5, 0}, 0.3)); }
BENCHMARK(BM_SphereSweepCubicMiss);

// A long sweep: a helix of 400 spheres (399 straight segments) around the view axis, through
// the hierarchy over its segments.
SphereSweep helix_sweep() {
  std::vector<SphereSweep::Sphere> helix;
  for (int i = 0; i < 400; ++i)
    helix.push_back({{std::cos(0.2 * i), 0.006 * i - 1.2, std::sin(0.2 * i)}, 0.08});
  return SphereSweep(SphereSweep::Kind::linear_spline, helix, kTilt);
}
void BM_SphereSweepLongHelixHit(benchmark::State& state) { run(state, helix_sweep(), camera_rays({0, 0, 0}, 0.8)); }
BENCHMARK(BM_SphereSweepLongHelixHit);

// An egg (two spheres and a spindle torus's quartic) and a lemon with flat ends.
void BM_OvusHit(benchmark::State& state) { run(state, Ovus(1, 0.5, Transform::translate({0, -0.7, 0}).then(kTilt)), camera_rays({0, 0, 0}, 0.5)); }
BENCHMARK(BM_OvusHit);
void BM_OvusMiss(benchmark::State& state) { run(state, Ovus(1, 0.5, Transform::translate({0, -0.7, 0}).then(kTilt)), camera_rays({2.5, 2.5, 0}, 0.3)); }
BENCHMARK(BM_OvusMiss);
void BM_LemonHit(benchmark::State& state) { run(state, Lemon({0, -1, 0}, 0.5, {0, 1, 0}, 0.3, 1.5, false, kTilt), camera_rays({0, 0, 0}, 0.4)); }
BENCHMARK(BM_LemonHit);
void BM_LemonMiss(benchmark::State& state) { run(state, Lemon({0, -1, 0}, 0.5, {0, 1, 0}, 0.3, 1.5, false, kTilt), camera_rays({2.5, 2.5, 0}, 0.3)); }
BENCHMARK(BM_LemonMiss);

Prism star() {
  std::vector<Prism::Segment> segments;
  for (int i = 0; i < 10; ++i) {
    auto at = [](int k) {
      const double a = k * std::numbers::pi / 5, r = k % 2 ? 0.45 : 1.0;
      return Prism::Point{r * std::cos(a), r * std::sin(a)};
    };
    segments.push_back({at(i), at(i + 1)});
  }
  return Prism(segments, -0.5, 0.5, false, false, kTilt);
}
void BM_PrismHit(benchmark::State& state) { run(state, star(), camera_rays({0, 0, 0}, 0.4)); }
BENCHMARK(BM_PrismHit);
void BM_PrismMiss(benchmark::State& state) { run(state, star(), camera_rays({2.2, 2.2, 0}, 0.3)); }
BENCHMARK(BM_PrismMiss);

// "Ray" in timrom (Debian's povray-includes), 0.5 thick, centred and turned: 3 glyphs of
// 19–40 quadratic pieces each.
Text ray_text() {
  const TrueTypeFont font = TrueTypeFont::read_file("/usr/share/povray-3.7/include/timrom.ttf");
  std::vector<Text::Glyph> glyphs;
  const double scale = 1.0 / font.units_per_em();
  double pen = 0;
  for (char32_t c : {U'R', U'a', U'y'}) {
    const std::uint16_t g = font.glyph_index(c);
    Text::Glyph glyph;
    for (const Text::Piece& p : font.outline(g).pieces)
      glyph.push_back({pen + p.x0 * scale, p.y0 * scale, pen + p.x1 * scale, p.y1 * scale, pen + p.x2 * scale,
                       p.y2 * scale});
    glyphs.push_back(glyph);
    pen += font.advance_width(g) * scale;
  }
  return Text(glyphs, 0.5, Transform::translate({-0.8, -0.3, -0.25}).then(kTilt));
}
void BM_TextHit(benchmark::State& state) { run(state, ray_text(), camera_rays({0, 0, 0}, 0.4)); }
BENCHMARK(BM_TextHit);
void BM_TextMiss(benchmark::State& state) { run(state, ray_text(), camera_rays({2.2, 2.2, 0}, 0.3)); }
BENCHMARK(BM_TextMiss);

Lathe bottle() {
  const std::array<double, 2> p[] = {{0, -1.2}, {0, -1}, {0.7, -0.9}, {0.9, 0}, {0.4, 0.8}, {0.6, 1.5}, {0.5, 1.6}, {0.4, 1.7}};
  std::vector<PlaneCurve> segments;
  for (int i = 1; i + 2 < 8; ++i) segments.push_back(PlaneCurve::catmull_rom({p[i - 1], p[i], p[i + 1], p[i + 2]}));
  return Lathe(segments, kTilt);
}
void BM_LatheHit(benchmark::State& state) { run(state, bottle(), camera_rays({0, 0, 0}, 0.5)); }
BENCHMARK(BM_LatheHit);
void BM_LatheMiss(benchmark::State& state) { run(state, bottle(), camera_rays({2.5, 2.5, 0}, 0.3)); }
BENCHMARK(BM_LatheMiss);

// A 10-point star (concave) polygon facing the camera.
Polygon star_polygon() {
  std::vector<Vec3> points;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 0.45 : 1.1, a = i * std::numbers::pi / 5;
    points.push_back({r * std::sin(a), r * std::cos(a), 0});
  }
  return Polygon({points}, kTilt);
}
void BM_PolygonHit(benchmark::State& state) { run(state, star_polygon(), camera_rays({0, 0, 0}, 0.35)); }
BENCHMARK(BM_PolygonHit);
void BM_PolygonMiss(benchmark::State& state) { run(state, star_polygon(), camera_rays({2.2, 2.2, 0}, 0.3)); }
BENCHMARK(BM_PolygonMiss);

// A 512 × 512 rolling field (0.5 M triangles) seen obliquely, as a landscape is: the grid
// walk crosses a few hundred cells per ray, skipping the 8 × 8 blocks the ray passes over.
HeightField landscape() {
  std::vector<std::uint16_t> samples;
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 512; ++i)
      samples.push_back(static_cast<std::uint16_t>(32767 + 30000 * std::sin(i * 0.05) * std::cos(j * 0.043)));
  const Transform place = Transform::translate({-0.5, 0, -0.5})
                              .then(Transform::scale({4, 0.6, 4}))
                              .then(Transform::rotate_degrees({-30, 0, 0}));
  return HeightField(HeightFieldData::from_samples(512, 512, samples, true, 0), place);
}
void BM_HeightFieldHit(benchmark::State& state) { run(state, landscape(), camera_rays({0, 0, 0}, 0.8)); }
BENCHMARK(BM_HeightFieldHit);
void BM_HeightFieldMiss(benchmark::State& state) { run(state, landscape(), camera_rays({0, 3.5, 0}, 0.4)); }
BENCHMARK(BM_HeightFieldMiss);

// The isosurface of a torus function (R 0.6, r 0.25) in its box: the compiled program's
// cost per step times the steps of the Lipschitz search.
Isosurface torus_isosurface() {
  auto f = std::make_shared<FunctionProgram>();
  auto node = [&](FunctionProgram::Op op, std::int32_t a = -1, std::int32_t b = -1, double v = 0,
                  std::uint8_t fn = 0) {
    FunctionProgram::Node n;
    n.op = op;
    n.a = a;
    n.b = b;
    n.value = v;
    n.function = fn;
    return f->add(n);
  };
  using Op = FunctionProgram::Op;
  const auto sqrt_of = [&](std::int32_t a) { return node(Op::unary, a, -1, 0, static_cast<std::uint8_t>(FunctionProgram::Unary::sqrt)); };
  const auto sq = [&](std::int32_t a) { return node(Op::mul, a, a); };
  const auto x = node(Op::variable, 0), y = node(Op::variable, 1), z = node(Op::variable, 2);
  const auto ring = node(Op::sub, sqrt_of(node(Op::add, sq(x), sq(z))), node(Op::constant, -1, -1, 0.6));
  f->set_root(node(Op::sub, sqrt_of(node(Op::add, sq(ring), sq(y))), node(Op::constant, -1, -1, 0.25)), 3, 3);
  Isosurface::Settings s;
  s.function = f;
  return Isosurface(s, Transform::rotate_degrees({60, 0, 20}));
}
void BM_IsosurfaceHit(benchmark::State& state) { run(state, torus_isosurface(), camera_rays({0, 0.5, 0}, 0.3)); }
BENCHMARK(BM_IsosurfaceHit);
void BM_IsosurfaceMiss(benchmark::State& state) { run(state, torus_isosurface(), camera_rays({1.4, 1.4, 0}, 0.2)); }
BENCHMARK(BM_IsosurfaceMiss);

// objects/fractal1.pov's quaternion julia_fractal (8 iterations, precision 15): each sample
// along the ray is one orbit of up to 8 squarings, ~27 samples across the bounding sphere.
JuliaFractal quaternion_julia() {
  JuliaFractal::Settings s;
  s.parameter = {-0.083, 0.0, -0.83, -0.025};
  s.max_iteration = 8;
  s.precision = 15;
  return JuliaFractal(s);
}
void BM_JuliaFractalHit(benchmark::State& state) { run(state, quaternion_julia(), camera_rays({0, 0, 0}, 0.25)); }
BENCHMARK(BM_JuliaFractalHit);
void BM_JuliaFractalMiss(benchmark::State& state) { run(state, quaternion_julia(), camera_rays({1.5, 1.5, 0}, 0.2)); }
BENCHMARK(BM_JuliaFractalMiss);

void BM_TorusSturmHit(benchmark::State& state) {
  const Torus t(1, 0.35, true, kFacing);
  run(state, t, camera_rays({1, 0, 0}, 0.25));
}
BENCHMARK(BM_TorusSturmHit);

void BM_TorusSturmMissThroughTheHole(benchmark::State& state) {
  const Torus t(1, 0.35, true, kFacing);
  run(state, t, camera_rays({0, 0, 0}, 0.2));
}
BENCHMARK(BM_TorusSturmMissThroughTheHole);

void BM_TorusSpans(benchmark::State& state) {
  const Torus t(1, 0.35, false, kFacing);
  const auto rays = camera_rays({0.5, 0, 0}, 0.8);
  SpanList spans;
  spans.reserve(8);
  std::size_t i = 0;
  for (auto _ : state) {
    spans.clear();
    t.spans(rays[i++ & (kRays - 1)], spans);
    benchmark::DoNotOptimize(spans.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TorusSpans);

// Root solvers on varied coefficients (from random roots), so the branches vary as in use.
std::vector<std::array<double, 5>> random_quartics() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<std::array<double, 5>> out;
  for (std::size_t i = 0; i < kRays; ++i) {
    // (t² + b1 t + c1)(t² + b2 t + c2): 0, 2 or 4 real roots.
    const double b1 = u(rng), c1 = u(rng), b2 = u(rng), c2 = u(rng);
    out.push_back({1, b1 + b2, c1 + c2 + b1 * b2, b1 * c2 + b2 * c1, c1 * c2});
  }
  return out;
}

void BM_SolveCubic(benchmark::State& state) {
  const auto q = random_quartics();
  double roots[3];
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(solve_cubic(q[i++ & (kRays - 1)].data() + 1, roots));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveCubic);

void BM_SolveQuartic(benchmark::State& state) {
  const auto q = random_quartics();
  double roots[4];
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(solve_quartic(q[i++ & (kRays - 1)].data(), roots));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveQuartic);

// The nearest root only, over [−1, 1.5] (about half the random quartics have one there).
void BM_FirstQuarticRoot(benchmark::State& state) {
  const auto q = random_quartics();
  double root;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(first_quartic_root(q[i++ & (kRays - 1)].data(), -1, 1.5, root));
    benchmark::DoNotOptimize(root);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FirstQuarticRoot);

void BM_SolveQuarticSturm(benchmark::State& state) {
  const auto q = random_quartics();
  double roots[4];
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(solve_polynomial_sturm(q[i++ & (kRays - 1)].data(), 4, -inf, inf, roots));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveQuarticSturm);

// POV-Ray's torus written as a quartic poly (the same surface as BM_Torus*), and a sextic.
std::vector<double> torus_as_poly(double R, double r) {
  std::vector<double> c(static_cast<std::size_t>(Poly::term_count(4)), 0.0);
  const double k = R * R - r * r;
  auto set = [&](int i, int j, int l, double v) { c[static_cast<std::size_t>(Poly::povray_term_index(4, i, j, l))] = v; };
  set(4, 0, 0, 1), set(0, 4, 0, 1), set(0, 0, 4, 1), set(2, 2, 0, 2), set(2, 0, 2, 2), set(0, 2, 2, 2);
  set(2, 0, 0, 2 * k - 4 * R * R), set(0, 2, 0, 2 * k), set(0, 0, 2, 2 * k - 4 * R * R), set(0, 0, 0, k * k);
  return c;
}
std::vector<double> rounded_cube_sextic() {
  std::vector<double> c(static_cast<std::size_t>(Poly::term_count(6)), 0.0);
  c[static_cast<std::size_t>(Poly::povray_term_index(6, 6, 0, 0))] = 1;
  c[static_cast<std::size_t>(Poly::povray_term_index(6, 0, 6, 0))] = 1;
  c[static_cast<std::size_t>(Poly::povray_term_index(6, 0, 0, 6))] = 1;
  c[static_cast<std::size_t>(Poly::povray_term_index(6, 0, 0, 0))] = -1;
  return c;
}

void BM_PolyQuarticTorusHit(benchmark::State& state) {
  const Poly p(4, torus_as_poly(1, 0.35), false, kFacing);
  run(state, p, camera_rays({1, 0, 0}, 0.25));
}
BENCHMARK(BM_PolyQuarticTorusHit);

void BM_PolyQuarticTorusMiss(benchmark::State& state) {
  const Poly p(4, torus_as_poly(1, 0.35), false, kFacing);  // unbounded: every miss solves the quartic
  run(state, p, camera_rays({2, 2, 0}, 0.3));
}
BENCHMARK(BM_PolyQuarticTorusMiss);

void BM_PolyQuarticSturmHit(benchmark::State& state) {
  const Poly p(4, torus_as_poly(1, 0.35), true, kFacing);
  run(state, p, camera_rays({1, 0, 0}, 0.25));
}
BENCHMARK(BM_PolyQuarticSturmHit);

void BM_PolySexticHit(benchmark::State& state) {
  const Poly p(6, rounded_cube_sextic(), false, kTilt);
  run(state, p, camera_rays({0, 0, 0}, 0.6));
}
BENCHMARK(BM_PolySexticHit);

void BM_PolySexticMiss(benchmark::State& state) {
  const Poly p(6, rounded_cube_sextic(), false, kTilt);
  run(state, p, camera_rays({2.5, 2.5, 0}, 0.3));
}
BENCHMARK(BM_PolySexticMiss);

void BM_TriangleHit(benchmark::State& state) {
  const Triangle t({-1, -1, 0}, {1.5, -1, 0.2}, {0, 1.5, -0.2}, kTilt);
  run(state, t, camera_rays({0, 0, 0}, 0.4));
}
BENCHMARK(BM_TriangleHit);

void BM_TriangleMiss(benchmark::State& state) {
  const Triangle t({-1, -1, 0}, {1.5, -1, 0.2}, {0, 1.5, -0.2}, kTilt);
  run(state, t, camera_rays({2.5, 2.5, 0}, 0.3));
}
BENCHMARK(BM_TriangleMiss);

void BM_SmoothTriangleHit(benchmark::State& state) {
  const Triangle t({-1, -1, 0}, {0, 0, -1}, {1.5, -1, 0.2}, {0.3, 0, -1}, {0, 1.5, -0.2}, {0, 0.3, -1}, kTilt);
  run(state, t, camera_rays({0, 0, 0}, 0.4));
}
BENCHMARK(BM_SmoothTriangleHit);

std::array<Vec3, 16> wavy_patch() {
  const double h[16] = {0, 1, -1, 0.5, 1, -2, 2.5, 0, -0.5, 2, -1.5, 1, 0.3, -1, 1, 0};
  std::array<Vec3, 16> c;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      c[static_cast<std::size_t>(4 * row + col)] = Vec3(col - 1.5, 0.3 * h[4 * row + col], row - 1.5);
  return c;
}

void BM_BicubicPatchHit(benchmark::State& state) {
  const BicubicPatch p(wavy_patch(), Transform::rotate_degrees({-70, 0, 0}));  // faces the camera
  run(state, p, camera_rays({0, 0, 0}, 0.12));
}
BENCHMARK(BM_BicubicPatchHit);

void BM_BicubicPatchMiss(benchmark::State& state) {
  const BicubicPatch p(wavy_patch(), Transform::rotate_degrees({-70, 0, 0}));
  run(state, p, camera_rays({2.5, 2.5, 0}, 0.3));
}
BENCHMARK(BM_BicubicPatchMiss);

void BM_BicubicPatchNormal(benchmark::State& state) {
  const BicubicPatch p(wavy_patch(), Transform::rotate_degrees({-70, 0, 0}));
  const auto rays = camera_rays({0, 0, 0}, 0.12);
  std::vector<std::pair<Ray, Hit>> hits;
  for (const Ray& r : rays)
    if (auto h = p.intersect(r, 0, inf)) hits.emplace_back(r, *h);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [ray, hit] = hits[i++ % hits.size()];
    benchmark::DoNotOptimize(p.normal(ray, hit));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BicubicPatchNormal);

// The wavy bicubic patch above as a NURBS with Bézier knots (one piece): the cost of the
// general-degree rational code against BicubicPatch's cubic one, on the same rays.
NurbsSurface wavy_bezier_nurbs() {
  NurbsSurface s;
  s.u_count = s.v_count = 4;
  s.u_knots = s.v_knots = {0, 0, 0, 0, 1, 1, 1, 1};
  for (const Vec3& c : wavy_patch()) s.points.push_back({c, 1});
  return s;
}

// A rational bicubic surface of 6 × 6 points with weights 0.5 to 2 and two interior knots
// each way (3 × 3 Bézier pieces), about as large on screen as the wavy patch.
NurbsSurface freeform_nurbs() {
  NurbsSurface s;
  s.u_count = s.v_count = 6;
  s.u_knots = s.v_knots = {0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1};
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      s.points.push_back({Vec3(0.6 * i - 1.5, 0.3 * std::sin(1.7 * i + 2.3 * j), 0.6 * j - 1.5),
                          0.5 + 0.375 * ((3 * i + 5 * j) % 5)});
  return s;
}

void BM_NurbsPatchBezierHit(benchmark::State& state) {
  const NurbsPatch p(wavy_bezier_nurbs(), Transform::rotate_degrees({-70, 0, 0}));
  run(state, p, camera_rays({0, 0, 0}, 0.12));
}
BENCHMARK(BM_NurbsPatchBezierHit);

void BM_NurbsPatchBezierMiss(benchmark::State& state) {
  const NurbsPatch p(wavy_bezier_nurbs(), Transform::rotate_degrees({-70, 0, 0}));
  run(state, p, camera_rays({2.5, 2.5, 0}, 0.3));
}
BENCHMARK(BM_NurbsPatchBezierMiss);

void BM_NurbsPatchRationalHit(benchmark::State& state) {
  const NurbsPatch p(freeform_nurbs(), Transform::rotate_degrees({-70, 0, 0}));
  run(state, p, camera_rays({0, 0, 0}, 0.12));
}
BENCHMARK(BM_NurbsPatchRationalHit);

void BM_NurbsPatchRationalMiss(benchmark::State& state) {
  const NurbsPatch p(freeform_nurbs(), Transform::rotate_degrees({-70, 0, 0}));
  run(state, p, camera_rays({2.5, 2.5, 0}, 0.3));
}
BENCHMARK(BM_NurbsPatchRationalMiss);

}  // namespace
}  // namespace solidray
