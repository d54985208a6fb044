#include "core/span_algebra.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <thread>

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Distinct fake surfaces: the algebra only carries the pointers.
const Shape* const A = reinterpret_cast<const Shape*>(0x1000);
const Shape* const B = reinterpret_cast<const Shape*>(0x2000);

Span span(double t0, double t1, const Shape* s = A) { return {{t0, s, 0}, {t1, s, 1}}; }

// The spans as (enter, exit) pairs, for compact expectations.
std::vector<std::pair<double, double>> ts(const SpanList& l) {
  std::vector<std::pair<double, double>> v;
  for (const Span& s : l) v.emplace_back(s.enter.t, s.exit.t);
  return v;
}
using Pairs = std::vector<std::pair<double, double>>;

SpanList unite(const SpanList& a, const SpanList& b) {
  SpanList out;
  unite_spans(a, b, out);
  return out;
}
SpanList intersect(const SpanList& a, const SpanList& b) {
  SpanList out;
  intersect_spans(a, b, out);
  return out;
}
SpanList subtract(const SpanList& a, const SpanList& b) {
  SpanList out;
  subtract_spans(a, b, out);
  return out;
}

TEST(SpanAlgebra, EmptyLists) {
  const SpanList none, one{span(1, 2)};
  EXPECT_TRUE(unite(none, none).empty());
  EXPECT_EQ(ts(unite(one, none)), ts(one));
  EXPECT_EQ(ts(unite(none, one)), ts(one));
  EXPECT_TRUE(intersect(one, none).empty());
  EXPECT_TRUE(intersect(none, one).empty());
  EXPECT_EQ(ts(subtract(one, none)), ts(one));
  EXPECT_TRUE(subtract(none, one).empty());
  SpanList c = none;
  complement_spans(c);
  EXPECT_EQ(ts(c), (Pairs{{-inf, inf}}));
}

TEST(SpanAlgebra, TouchingSpansMergeInAUnionAndVanishInAnIntersection) {
  const SpanList a{span(0, 1, A)}, b{span(1, 2, B)};
  const SpanList u = unite(a, b);
  ASSERT_EQ(ts(u), (Pairs{{0, 2}}));
  EXPECT_EQ(u[0].enter.shape, A);
  EXPECT_EQ(u[0].exit.shape, B);
  EXPECT_TRUE(intersect(a, b).empty());
  EXPECT_EQ(ts(subtract(a, b)), (Pairs{{0, 1}}));  // touching removes nothing
  EXPECT_EQ(ts(subtract(b, a)), (Pairs{{1, 2}}));
  // Touching spans within one list (a union's inner boundary) are merged too.
  EXPECT_EQ(ts(unite(SpanList{span(0, 1), span(1, 3)}, {})), (Pairs{{0, 3}}));
}

TEST(SpanAlgebra, NestedSpans) {
  const SpanList outer{span(0, 10, A)}, inner{span(3, 4, B)};
  EXPECT_EQ(ts(unite(outer, inner)), (Pairs{{0, 10}}));
  EXPECT_EQ(ts(unite(inner, outer)), (Pairs{{0, 10}}));
  const SpanList i = intersect(outer, inner);
  ASSERT_EQ(ts(i), (Pairs{{3, 4}}));
  EXPECT_EQ(i[0].enter.shape, B);
  const SpanList d = subtract(outer, inner);
  ASSERT_EQ(ts(d), (Pairs{{0, 3}, {4, 10}}));
  // The walls of the hole come from B and are flipped; A's own ends are not.
  EXPECT_FALSE(d[0].enter.flip);
  EXPECT_EQ(d[0].exit.shape, B);
  EXPECT_TRUE(d[0].exit.flip);
  EXPECT_TRUE(d[1].enter.flip);
  EXPECT_FALSE(d[1].exit.flip);
  EXPECT_TRUE(subtract(inner, outer).empty());
}

TEST(SpanAlgebra, IdenticalSpans) {
  const SpanList a{span(1, 2, A)}, b{span(1, 2, B)};
  const SpanList u = unite(a, b), i = intersect(a, b);
  ASSERT_EQ(ts(u), (Pairs{{1, 2}}));
  ASSERT_EQ(ts(i), (Pairs{{1, 2}}));
  EXPECT_EQ(u[0].enter.shape, A);  // ties: the first operand's surface
  EXPECT_EQ(i[0].enter.shape, A);
  EXPECT_EQ(i[0].exit.shape, A);
  EXPECT_TRUE(subtract(a, b).empty());  // a shared face goes with the subtracted solid
}

TEST(SpanAlgebra, ZeroLengthSpansVanish) {
  const SpanList a{span(1, 1), span(2, 3)}, b{span(2.5, 2.5, B)};
  EXPECT_EQ(ts(unite(a, {})), (Pairs{{2, 3}}));
  EXPECT_EQ(ts(unite(a, b)), (Pairs{{2, 3}}));
  EXPECT_TRUE(intersect(a, b).empty());
  EXPECT_EQ(ts(subtract(a, b)), (Pairs{{2, 3}}));  // a zero-length cut leaves no gap
  SpanList in_place{span(4, 4), span(0, 1)};
  unite_in_place(in_place);
  EXPECT_EQ(ts(in_place), (Pairs{{0, 1}}));
}

TEST(SpanAlgebra, InfiniteEnds) {
  // Two half-spaces t < 2 and t > 1, as planes give them.
  const SpanList below{span(-inf, 2, A)}, above{span(1, inf, B)};
  EXPECT_EQ(ts(intersect(below, above)), (Pairs{{1, 2}}));
  EXPECT_EQ(ts(unite(below, above)), (Pairs{{-inf, inf}}));
  EXPECT_EQ(ts(subtract(below, above)), (Pairs{{-inf, 1}}));
  EXPECT_EQ(ts(subtract(above, below)), (Pairs{{2, inf}}));
  SpanList c = below;
  complement_spans(c);
  ASSERT_EQ(ts(c), (Pairs{{2, inf}}));
  EXPECT_TRUE(c[0].enter.flip);
  EXPECT_EQ(c[0].enter.shape, A);
  EXPECT_EQ(c[0].exit.shape, nullptr);
  SpanList whole{span(-inf, inf)};
  complement_spans(whole);
  EXPECT_TRUE(whole.empty());
}

TEST(SpanAlgebra, ComplementOfSeveralSpansAndTwiceIsIdentity) {
  SpanList l{span(0, 1), span(1, 2), span(3, 4)};
  complement_spans(l);
  EXPECT_EQ(ts(l), (Pairs{{-inf, 0}, {2, 3}, {4, inf}}));  // the zero gap at 1 is dropped
  complement_spans(l);
  EXPECT_EQ(ts(l), (Pairs{{0, 2}, {3, 4}}));
  for (const Span& s : l) EXPECT_FALSE(s.enter.flip || s.exit.flip);
}

TEST(SpanAlgebra, ComplementAfterAPrefix) {
  SpanList l{span(-5, -4), span(0, 1)};
  complement_spans(l, 1);
  EXPECT_EQ(ts(l), (Pairs{{-5, -4}, {-inf, 0}, {1, inf}}));
}

TEST(SpanAlgebra, OneCutterAcrossTwoSpans) {
  const SpanList a{span(0, 2), span(3, 5)}, b{span(1, 4, B)};
  EXPECT_EQ(ts(subtract(a, b)), (Pairs{{0, 1}, {4, 5}}));
  EXPECT_EQ(ts(intersect(a, b)), (Pairs{{1, 2}, {3, 4}}));
  EXPECT_EQ(ts(unite(a, b)), (Pairs{{0, 5}}));
}

TEST(SpanAlgebra, FirstSurfaceEndSkipsOpenEnds) {
  SpanList l{span(1, 2), span(3, 4)};
  l[0].enter.shape = nullptr;  // an open cut
  const SpanEnd* e = first_surface_end(l, 0, inf);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->t, 2);
  EXPECT_EQ(first_surface_end(l, 2, inf)->t, 3);
  EXPECT_EQ(first_surface_end(l, 0, 1.5), nullptr);
  EXPECT_EQ(first_surface_end(l, 4, inf), nullptr);
  l[0].exit.part = -1;  // a primitive's end without a surface (an open cap)
  EXPECT_EQ(first_surface_end(l, 0, inf)->t, 3);
}

// Random lists against a point-sampled reference: membership of every sample point.
bool member(const SpanList& l, double t) {
  for (const Span& s : l)
    if (t > s.enter.t && t < s.exit.t) return true;
  return false;
}

SpanList random_list(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(0, 5), grid(0, 20);
  std::vector<int> cuts;
  for (int i = count(rng) * 2; i > 0; --i) cuts.push_back(grid(rng));
  std::sort(cuts.begin(), cuts.end());
  SpanList l;
  for (std::size_t i = 0; i + 1 < cuts.size(); i += 2) l.push_back(span(cuts[i], cuts[i + 1]));
  return l;  // may hold zero-length and touching spans
}

void expect_normal(const SpanList& l) {
  for (std::size_t i = 0; i < l.size(); ++i) {
    EXPECT_LT(l[i].enter.t, l[i].exit.t);
    if (i > 0) {
      EXPECT_LT(l[i - 1].exit.t, l[i].enter.t);
    }
  }
}

TEST(SpanAlgebra, RandomListsMatchPointwiseSetOperations) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const SpanList a = random_list(rng), b = random_list(rng);
    const SpanList u = unite(a, b), i = intersect(a, b), d = subtract(a, b);
    SpanList c = a, n = a;
    complement_spans(c);
    n.insert(n.end(), b.begin(), b.end());
    unite_in_place(n);
    for (const SpanList* l : std::initializer_list<const SpanList*>{&u, &i, &d, &c, &n}) expect_normal(*l);
    for (double t = -0.75; t < 21; t += 0.5) {
      EXPECT_EQ(member(u, t), member(a, t) || member(b, t));
      EXPECT_EQ(member(i, t), member(a, t) && member(b, t));
      EXPECT_EQ(member(d, t), member(a, t) && !member(b, t));
      EXPECT_EQ(member(c, t), !member(a, t));
      EXPECT_EQ(member(n, t), member(u, t));
    }
    if (HasFailure()) break;
  }
}

// unite_in_place sorts short lists (≤ 16 spans) itself and longer ones with std::sort: both
// give the pointwise union in normal form; on short lists, where entries tie, the earlier
// span's entry is kept (a stable order, the one std::sort gives on ranges that short).
TEST(SpanAlgebra, UniteInPlaceShortAndLongLists) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> grid(0, 30), length(0, 4);
  const Shape* const shapes[] = {A, B, reinterpret_cast<const Shape*>(0x3000)};
  for (int trial = 0; trial < 3000; ++trial) {
    const int count = trial % 41;  // 0 … 40 spans, in no order
    SpanList l;
    for (int k = 0; k < count; ++k) {
      const int t0 = grid(rng);
      l.push_back(span(t0, t0 + length(rng), shapes[k % 3]));
    }
    SpanList united = l;
    SpanList with_prefix{span(-10, -9, B)};  // a prefix that must stay untouched
    with_prefix.insert(with_prefix.end(), l.begin(), l.end());
    unite_in_place(united);
    unite_in_place(with_prefix, 1);
    expect_normal(united);
    ASSERT_GE(with_prefix.size(), 1u);
    EXPECT_EQ(with_prefix[0].enter.t, -10);
    for (double t = -0.5; t < 36; t += 1) {  // between the integer ends: touching spans merge
      bool in = false;
      for (const Span& s : l) in = in || (t > s.enter.t && t < s.exit.t);
      EXPECT_EQ(member(united, t), in) << "t = " << t;
    }
    // Short lists: each united span starts where the first span (in input order) of its
    // lowest entry does. (Longer ones go through std::sort, whose order of ties is unspecified.)
    for (const Span& u : united) {
      if (count > 16) break;
      const Span* first = nullptr;
      for (const Span& s : l)
        if (s.enter.t == u.enter.t && s.enter.t < s.exit.t && !first) first = &s;
      ASSERT_NE(first, nullptr);
      EXPECT_EQ(u.enter.shape, first->enter.shape) << "trial " << trial;
    }
    EXPECT_EQ(with_prefix.size(), united.size() + 1);
    if (HasFailure()) break;
  }
}

TEST(SpanAlgebra, ScratchListsNest) {
  ScratchSpans outer;
  outer->push_back(span(0, 1));
  {
    ScratchSpans inner;
    EXPECT_TRUE(inner->empty());
    EXPECT_NE(&*inner, &*outer);
  }
  EXPECT_EQ(outer->size(), 1u);
}

// Leases deeper than the pool has been grow it without moving the lists already on loan;
// a second pass at the same depth reuses the same lists (empty, capacity kept), and another
// thread has lists of its own.
void lease_nested(int depth, std::vector<SpanList*>& seen) {
  if (depth == 0) return;
  ScratchSpans lease;
  EXPECT_TRUE(lease->empty());
  for (int i = 0; i < 40; ++i) lease->push_back(span(i, i + 0.5));
  seen.push_back(&*lease);
  lease_nested(depth - 1, seen);
  EXPECT_EQ(lease->size(), 40u);  // not touched by the deeper leases
  EXPECT_EQ(lease->back().exit.t, 39.5);
}

TEST(SpanAlgebra, ScratchPoolGrowsAndIsReused) {
  std::vector<SpanList*> first, second;
  lease_nested(150, first);
  lease_nested(150, second);
  EXPECT_EQ(first, second);
  std::sort(first.begin(), first.end());
  EXPECT_EQ(std::unique(first.begin(), first.end()), first.end());  // all distinct
  {
    ScratchSpans again;
    EXPECT_TRUE(again->empty());
    EXPECT_GE(again->capacity(), 40u);  // warm: no allocation on the next query
  }
  std::vector<SpanList*> other;
  std::thread([&] { lease_nested(3, other); }).join();
  for (SpanList* l : other) EXPECT_EQ(std::find(second.begin(), second.end(), l), second.end());
}

}  // namespace
}  // namespace solidray
