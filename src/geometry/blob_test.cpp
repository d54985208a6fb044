#include "geometry/blob.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

Blob::Component sphere(const Vec3& c, double r, double s, const Transform& placement = {}) {
  Blob::Component k;
  k.a = c;
  k.radius = r;
  k.strength = s;
  k.placement = placement;
  return k;
}

Blob::Component cylinder(const Vec3& a, const Vec3& b, double r, double s) {
  Blob::Component k;
  k.cylinder = true;
  k.a = a;
  k.b = b;
  k.radius = r;
  k.strength = s;
  return k;
}

// The points where POV-Ray 3.7's trace() met these blobs (#debug, 6 digits).
TEST(Blob, MeetsPovRaysTracePoints) {
  const Ray along_x{{-5, 0, 0}, {1, 0, 0}}, along_y{{0, -5, 0}, {0, 1, 0}};
  auto at = [](const Blob& b, const Ray& r) {
    const auto h = b.intersect(r, 0, inf);
    return h ? r.at(h->t) : Vec3(0.0);
  };
  EXPECT_NEAR(at(Blob({sphere({0, 0, 0}, 1, 1)}, 0.5, false), along_x).x, -0.541196, 1e-6);
  const Blob two({sphere({-0.4, 0, 0}, 1, 1), sphere({0.4, 0, 0}, 1, 1)}, 0.6, false);
  EXPECT_NEAR(at(two, along_y).y, -0.540627, 1e-6);
  const Ray off{{-5, 0.1, 0}, {1, 0, 0}};
  EXPECT_NEAR(at(two, off).x, -0.864116, 1e-6);
  const auto h = two.intersect(off, 0, inf);
  EXPECT_NEAR(length(two.normal(off, *h) - Vec3(-0.977566, 0.210630, 0)), 0, 2e-6);
  const Blob capsule({cylinder({-1, 0, 0}, {1, 0, 0}, 0.5, 1)}, 0.3, false);
  EXPECT_NEAR(at(capsule, along_y).y, -0.336258, 1e-6);
  EXPECT_NEAR(at(capsule, along_x).x, -1.336258, 1e-6);
  EXPECT_NEAR(at(Blob({sphere({0, 0, 0}, 1, 1, Transform::scale({2, 1, 1}))}, 0.3, false), along_x).x, -1.345032, 1e-6);
  const Blob carved({sphere({0, 0, 0}, 1, 1), sphere({0.5, 0, 0}, 0.6, -0.5)}, 0.3, false);
  EXPECT_NEAR(at(carved, Ray{{5, 0, 0}, {-1, 0, 0}}).x, 0.365325, 1e-6);
  EXPECT_TRUE(carved.inside({0, 0, 0}));
  EXPECT_FALSE(carved.inside({0.45, 0, 0}));
  EXPECT_THROW(Blob({sphere({0, 0, 0}, 1, 1)}, 0, false), InputError);
  EXPECT_THROW(Blob({cylinder({1, 0, 0}, {1, 0, 0}, 1, 1)}, 0.5, false), InputError);
}

TEST(Blob, Properties) {
  const Transform turn = Transform::rotate_degrees({30, 10, 50}).then(Transform::scale({1, 1.5, 0.7}));
  const std::vector<Blob::Component> parts = {sphere({-0.5, 0, 0}, 0.9, 1), sphere({0.5, 0.2, 0}, 0.8, 1.2),
                                              sphere({0, 0.6, 0.3}, 0.5, -0.6, turn),
                                              cylinder({-0.6, -0.5, 0}, {0.6, -0.7, 0.4}, 0.45, 0.9)};
  for (bool sturm : {false, true}) {
    SCOPED_TRACE(sturm ? "sturm" : "closed form");
    const Blob blob(parts, 0.35, sturm);
    testing::check_shape_properties(blob, [&](const Vec3& p) {
      double f = 0;
      for (const auto& c : parts) {
        const Vec3 q = c.placement.inverse_point(p);
        Vec3 w = q - c.a;
        if (c.cylinder) {
          const Vec3 e = normalize(c.b - c.a);
          w -= e * std::clamp(dot(w, e), 0.0, length(c.b - c.a));
        }
        const double u = 1 - dot(w, w) / (c.radius * c.radius);
        if (u > 0) f += c.strength * u * u;
      }
      return 0.35 - f;
    }, {{Vec3(-1.6), Vec3(1.6)}, 6, 4000});
  }
}

// Component textures: the weights at a hit are the components' shares |S·(1 − d²/R²)²| of
// the field there (negative components by magnitude, untextured ones as the blob's own
// material, equal materials summed), normalised; the weights POV-Ray's renders follow.
TEST(Blob, PartMaterialsWeighComponentsByTheirShareOfTheField) {
  // Red (1) at x = −0.5, blue (2) at x = 0.5, a negative green (3) one above, and an
  // untextured one below; the blob is moved as a whole.
  Blob b({sphere({-0.5, 0, 0}, 1, 1), sphere({0.5, 0, 0}, 1, 1), sphere({0, 0.5, -0.5}, 0.8, -0.5),
          sphere({0, -0.6, 0}, 1.3, 1)},
         0.5, false, Transform::translate({3, 0, 0}));
  b.attributes.material = 7;
  // Without component materials: the blob's own, whole.
  const Ray ray{{3 - 0.15, 0.1, -5}, {0, 0, 1}};
  const auto hit = b.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  const Shape::PartMaterials plain = b.part_materials(ray, *hit);
  ASSERT_EQ(plain.count, 1);
  EXPECT_EQ(plain.material[0], 7u);
  b.set_component_materials({1, 2, 3, Blob::own_material});
  const Vec3 p = ray.at(hit->t) - Vec3(3, 0, 0);
  auto share = [&](const Vec3& c, double r, double s) {
    const double u = 1 - length_squared(p - c) / (r * r);
    return u > 0 ? std::abs(s * u * u) : 0.0;
  };
  const double w[4] = {share({-0.5, 0, 0}, 1, 1), share({0.5, 0, 0}, 1, 1), share({0, 0.5, -0.5}, 0.8, -0.5),
                       share({0, -0.6, 0}, 1.3, 1)};
  ASSERT_GT(w[2], 0.1);  // the negative one reaches the point
  ASSERT_GT(w[3], 0.0);  // and so does the untextured one
  const double total = w[0] + w[1] + w[2] + w[3];
  const Shape::PartMaterials parts = b.part_materials(ray, *hit);
  ASSERT_EQ(parts.count, 4);
  const std::uint32_t expected[4] = {1, 2, 3, 7};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(parts.material[k], expected[k]);
    EXPECT_NEAR(parts.weight[k], w[k] / total, 1e-9) << k;
  }
  // Components with the same material are one entry; components out of reach are left out.
  b.set_component_materials({1, 1, 3, 1});
  const Shape::PartMaterials merged = b.part_materials(ray, *hit);
  ASSERT_EQ(merged.count, 2);
  EXPECT_EQ(merged.material[0], 1u);
  EXPECT_NEAR(merged.weight[0], (w[0] + w[1] + w[3]) / total, 1e-9);
  EXPECT_EQ(merged.material[1], 3u);
  EXPECT_NEAR(merged.weight[1], w[2] / total, 1e-9);
  const Ray far_left{{3 - 1.0, 0, -5}, {0, 0, 1}};  // red and the untextured one only
  const auto left = b.intersect(far_left, 0, inf);
  ASSERT_TRUE(left);
  const Shape::PartMaterials one = b.part_materials(far_left, *left);
  ASSERT_EQ(one.count, 1);
  EXPECT_EQ(one.material[0], 1u);
  EXPECT_DOUBLE_EQ(one.weight[0], 1);
}

// More materials meet than PartMaterials holds: the largest shares are kept, renormalised.
TEST(Blob, PartMaterialsKeepTheLargestShares) {
  std::vector<Blob::Component> parts;
  std::vector<std::uint32_t> materials;
  const int n = Shape::PartMaterials::capacity + 3;
  for (int k = 0; k < n; ++k) {
    // All reach the origin; component k's share there is (1 + k)·(1 − 0.25)².
    parts.push_back(sphere({0, 0, 0.5 * (k % 2 ? 1 : -1)}, 1, 1.0 + k));
    materials.push_back(static_cast<std::uint32_t>(10 + k));
  }
  Blob b(parts, 1e3, false);  // a threshold no point reaches: asked at a made-up hit
  b.set_component_materials(materials);
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  Hit hit;
  hit.t = 5;
  hit.shape = &b;
  const Shape::PartMaterials m = b.part_materials(ray, hit);
  ASSERT_EQ(m.count, Shape::PartMaterials::capacity);
  double kept = 0;
  for (int k = n - Shape::PartMaterials::capacity; k < n; ++k) kept += 1.0 + k;
  double sum = 0;
  for (int i = 0; i < m.count; ++i) {
    const int k = static_cast<int>(m.material[i]) - 10;
    EXPECT_GE(k, n - Shape::PartMaterials::capacity) << "a small share was kept";
    EXPECT_NEAR(m.weight[i], (1.0 + k) / kept, 1e-12);
    sum += m.weight[i];
  }
  EXPECT_NEAR(sum, 1, 1e-12);
}

}  // namespace
}  // namespace solidray
