#include "core/span_algebra.hpp"

#include <algorithm>
#include <limits>

#include "core/small_sort.hpp"

namespace solidray {

void append_span(SpanList& out, std::size_t first, const Span& s) {
  if (!(s.enter.t < s.exit.t)) return;  // zero length (or NaN): no volume
  if (out.size() > first && out.back().exit.t >= s.enter.t) {
    if (s.exit.t > out.back().exit.t) out.back().exit = s.exit;
    return;
  }
  out.push_back(s);
}

void unite_spans(std::span<const Span> a, std::span<const Span> b, SpanList& out) {
  const std::size_t first = out.size();
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    // Take whichever span enters first (a at ties); append_span merges the overlaps.
    if (j == b.size() || (i < a.size() && a[i].enter.t <= b[j].enter.t))
      append_span(out, first, a[i++]);
    else
      append_span(out, first, b[j++]);
  }
}

void intersect_spans(std::span<const Span> a, std::span<const Span> b, SpanList& out) {
  const std::size_t first = out.size();
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const SpanEnd& enter = a[i].enter.t >= b[j].enter.t ? a[i].enter : b[j].enter;
    const SpanEnd& exit = a[i].exit.t <= b[j].exit.t ? a[i].exit : b[j].exit;
    append_span(out, first, {enter, exit});
    // The span that ends first can overlap nothing further in the other list.
    if (a[i].exit.t <= b[j].exit.t)
      ++i;
    else
      ++j;
  }
}

namespace {
SpanEnd flipped(SpanEnd e) {
  e.flip = !e.flip;
  return e;
}
}  // namespace

void subtract_spans(std::span<const Span> a, std::span<const Span> b, SpanList& out) {
  const std::size_t first = out.size();
  std::size_t j = 0;
  for (const Span& s : a) {
    // b spans that end at or before this span starts cannot cut it, nor any later one.
    while (j < b.size() && b[j].exit.t <= s.enter.t) ++j;
    SpanEnd start = s.enter;
    std::size_t k = j;
    for (; k < b.size() && b[k].enter.t < s.exit.t; ++k) {
      // b[k] overlaps s: what is left of s before b[k], then s resumes where b[k] ends.
      if (b[k].enter.t > start.t) append_span(out, first, {start, flipped(b[k].enter)});
      if (b[k].exit.t > start.t) start = flipped(b[k].exit);
    }
    append_span(out, first, {start, s.exit});
    // The last b span seen may reach into the next span of a, so it is looked at again.
    j = k > j ? k - 1 : j;
  }
}

void complement_spans(SpanList& spans, std::size_t first) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Each gap ends where the next span begins, so gap k can overwrite span k (write index
  // w never passes read index r). Spans of zero length are no span; gaps of zero length
  // (touching spans, a span that reaches ±∞) are dropped.
  SpanEnd previous_exit{-inf, nullptr, 0, false};
  std::size_t w = first;
  for (std::size_t r = first; r < spans.size(); ++r) {
    const Span own = spans[r];
    if (!(own.enter.t < own.exit.t)) continue;
    if (previous_exit.t < own.enter.t) spans[w++] = {previous_exit, flipped(own.enter)};
    previous_exit = flipped(own.exit);
  }
  spans.resize(w);
  if (previous_exit.t < inf) spans.push_back({previous_exit, SpanEnd{inf, nullptr, 0, false}});
}

void unite_in_place(SpanList& spans, std::size_t first) {
  const auto begin = spans.begin() + static_cast<std::ptrdiff_t>(first);
  const auto by_entry = [](const Span& x, const Span& y) { return x.enter.t < y.enter.t; };
  if (spans.end() - begin <= 16) {
    // The few spans of a typical query (the cutters near a ray), sorted inline without
    // std::sort's calls; equal entries keep their order either way (core/small_sort.hpp).
    sort_small(begin, spans.end(), by_entry);
  } else {
    std::sort(begin, spans.end(), by_entry);
  }
  // One sweep, writing the merged spans over the sorted ones (the write index never passes
  // the read index).
  std::size_t w = first;
  for (std::size_t r = first; r < spans.size(); ++r) {
    const Span s = spans[r];
    if (!(s.enter.t < s.exit.t)) continue;
    if (w > first && spans[w - 1].exit.t >= s.enter.t) {
      if (s.exit.t > spans[w - 1].exit.t) spans[w - 1].exit = s.exit;
    } else {
      spans[w++] = s;
    }
  }
  spans.resize(w);
}

void open_ends(SpanList& spans, std::size_t first) {
  for (std::size_t i = first; i < spans.size(); ++i) {
    spans[i].enter.shape = nullptr;
    spans[i].exit.shape = nullptr;
  }
}

const SpanEnd* first_surface_end(std::span<const Span> spans, double t_min, double t_max) {
  for (const Span& s : spans) {
    if (s.enter.t >= t_max) return nullptr;
    if (s.enter.t > t_min && on_surface(s.enter)) return &s.enter;
    if (s.exit.t >= t_max) return nullptr;
    if (s.exit.t > t_min && on_surface(s.exit)) return &s.exit;
  }
  return nullptr;
}

namespace scratch_detail {

constinit thread_local ScratchPool scratch_pool;

namespace {
// The owners of this thread's lists (stable addresses: a lease keeps a pointer while later
// leases grow the pool) and the pointer array that scratch_pool reads.
struct ScratchOwner {
  std::vector<std::unique_ptr<SpanList>> lists;
  std::vector<SpanList*> pointers;
  ~ScratchOwner() { scratch_pool = {}; }  // the thread ends: no list is left to lease
};
thread_local ScratchOwner scratch_owner;
}  // namespace

SpanList* grow_scratch_pool() {
  ScratchOwner& owner = scratch_owner;
  owner.lists.push_back(std::make_unique<SpanList>());
  owner.pointers.push_back(owner.lists.back().get());
  scratch_pool.lists = owner.pointers.data();
  scratch_pool.size = owner.pointers.size();
  return owner.pointers.back();
}

}  // namespace scratch_detail

}  // namespace solidray
