#include "scene/copy_on_write.hpp"

#include <gtest/gtest.h>

#include <string>

#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

TEST(CopyOnWrite, CopiesShareUntilOneIsChanged) {
  CopyOnWrite<std::string> a;
  EXPECT_FALSE(a);
  a = std::string("ball");
  ASSERT_TRUE(a.has_value());
  CopyOnWrite<std::string> b = a;
  EXPECT_TRUE(b.shares_with(a));
  const CopyOnWrite<std::string>& read = b;
  EXPECT_EQ(*read, "ball");  // reading does not copy
  EXPECT_TRUE(b.shares_with(a));
  b->append(" 2");  // the first change copies
  EXPECT_FALSE(b.shares_with(a));
  EXPECT_EQ(*std::as_const(a), "ball");
  EXPECT_EQ(*std::as_const(b), "ball 2");
  b.mutate() += "!";  // no longer shared: changed in place
  EXPECT_EQ(*std::as_const(b), "ball 2!");
  a = std::nullopt;
  EXPECT_FALSE(a);
  EXPECT_TRUE(b);
}

TEST(CopyOnWrite, AssigningAValueKeepsOtherCopiesIntact) {
  CopyOnWrite<std::string> a = std::string("one");
  const auto b = a;
  a = std::string("two");  // shared: new storage; b keeps the old value
  EXPECT_EQ(*b, "one");
  EXPECT_EQ(*std::as_const(a), "two");
  EXPECT_FALSE(a.shares_with(b));
  const std::string* storage = &*std::as_const(a);
  a = std::string("three");  // not shared: the storage is reused
  EXPECT_EQ(&*std::as_const(a), storage);
  EXPECT_EQ(*std::as_const(a), "three");
}

// A declared object used twice as written shares its texture; a copy that is moved (its
// texture moves with it) gets its own, and the declared value keeps the original.
TEST(CopyOnWrite, ObjectCopiesShareTheirTextureUntilChanged) {
  const SceneDescription scene = parse(
      "#declare B = sphere { 0, 1 pigment { rgb <1, 0, 0> } }\n"
      "object { B } object { B } object { B translate <5, 0, 0> } object { B pigment { rgb 1 } }");
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_TRUE(scene.objects[0].texture.shares_with(scene.objects[1].texture));
  EXPECT_FALSE(scene.objects[2].texture.shares_with(scene.objects[0].texture));
  EXPECT_FALSE(scene.objects[3].texture.shares_with(scene.objects[0].texture));
  EXPECT_EQ(scene.objects[0].texture->pigment.world_from_pattern.point({0, 0, 0}), Vec3(0, 0, 0));
  EXPECT_EQ(scene.objects[2].texture->pigment.world_from_pattern.point({0, 0, 0}), Vec3(5, 0, 0));
  EXPECT_EQ(scene.objects[0].texture->pigment.colors[0].rgb, Color(1, 0, 0));
  EXPECT_EQ(scene.objects[3].texture->pigment.colors[0].rgb, Color(1, 1, 1));
}

TEST(CopyOnWriteVector, CopiesShareTheirElementsUntilOneIsChanged) {
  CopyOnWriteVector<int> a{1, 2};
  EXPECT_EQ(a.size(), 2u);
  const CopyOnWriteVector<int> b = a;
  EXPECT_TRUE(b.shares_with(a));
  a.push_back(3);
  EXPECT_FALSE(b.shares_with(a));
  EXPECT_EQ(b.size(), 2u);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[2], 3);
  int sum = 0;
  for (int v : b) sum += v;
  EXPECT_EQ(sum, 3);
  const CopyOnWriteVector<int> empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.begin(), empty.end());
}

// A declared CSG object used as written shares its children; one given another child
// gets its own, and the others keep theirs.
TEST(CopyOnWriteVector, CsgCopiesShareTheirChildrenUntilChanged) {
  const SceneDescription scene = parse(
      "#declare U = union { sphere { 0, 1 } sphere { x, 1 } }\n"
      "object { U } object { U rotate y * 90 } object { U sphere { y, 1 } }");
  ASSERT_EQ(scene.objects.size(), 3u);
  const auto& c0 = std::get<CsgDesc>(scene.objects[0].primitive).children;
  const auto& c1 = std::get<CsgDesc>(scene.objects[1].primitive).children;
  const auto& c2 = std::get<CsgDesc>(scene.objects[2].primitive).children;
  EXPECT_TRUE(c0.shares_with(c1));  // a transformation moves the CSG, not its children
  EXPECT_FALSE(c2.shares_with(c0));
  EXPECT_EQ(c0.size(), 2u);
  ASSERT_EQ(c2.size(), 3u);
  EXPECT_EQ(std::get<SphereDesc>(c2[2].primitive).centre, Vec3(0, 1, 0));
}

}  // namespace
}  // namespace solidray
