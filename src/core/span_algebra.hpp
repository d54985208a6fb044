#pragma once
// Set operations on span lists: the solid intervals of a ray inside two solids combined by
// union, intersection or difference with one linear merge of the two ordered lists (no
// point-in-solid tests). Every input is an ordered list of disjoint spans (touching spans
// allowed); every output is appended to `out` as a *normal* list: ordered, touching and
// overlapping spans merged, spans of zero length dropped. Ends keep their SpanEnd (surface
// shape and part), so the normal of a hit comes from the surface it lies on; ends that
// come from a complemented or subtracted operand have `flip` toggled. ±∞ ends work.
//
// Ties (coincident surfaces) are decided the same way for every ray, so a face shared by
// two operands is either kept or removed consistently, never speckled: in a union or an
// intersection the end of `a` wins; in a difference, a face that the subtracted solid
// shares with `a` is removed with it (and spans that merely touch remove nothing).

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "core/span.hpp"

namespace solidray {

// Appends `s` to the normal list `out[first..]`, merging it with the last span if they
// touch or overlap (`s` must not start before that span does) and dropping it if empty.
void append_span(SpanList& out, std::size_t first, const Span& s);

// a ∪ b, a ∩ b, a − b (the ends taken from b flipped), each appended to `out`.
// `out` must not alias an input.
void unite_spans(std::span<const Span> a, std::span<const Span> b, SpanList& out);
void intersect_spans(std::span<const Span> a, std::span<const Span> b, SpanList& out);
void subtract_spans(std::span<const Span> a, std::span<const Span> b, SpanList& out);

// The complement along the whole line of the normal list spans[first..], in place: the
// gaps (−∞, s₀), (s₀, s₁), …, (sₙ, +∞) with every end's flip toggled. The infinite ends
// carry no shape. `spans[first..]` may be empty (the complement is then the whole line).
void complement_spans(SpanList& spans, std::size_t first = 0);

// The n-ary union: spans[first..] is any number of ordered lists concatenated (one per
// operand of a union with many children); rewrites it in place as their normal union.
// O(k log k) in the number k of spans (sort by entry, then one sweep).
void unite_in_place(SpanList& spans, std::size_t first = 0);

// Marks every end of spans[first..] as lying on no surface (shape = nullptr): for the
// cuts a clipped_by makes.
void open_ends(SpanList& spans, std::size_t first = 0);

// Whether a span end lies on a surface that can be hit. Two kinds of ends bound a solid
// without a surface there: the cuts of clipped_by (no shape) and the ends that primitives
// mark with a negative part (the missing caps of an open cylinder or cone, the plane of a
// disc outside its annulus).
inline bool on_surface(const SpanEnd& e) { return e.shape != nullptr && e.part >= 0; }

// The first end with enter or exit t in (t_min, t_max) that lies on a surface, or nullptr.
// spans must be ordered.
const SpanEnd* first_surface_end(std::span<const Span> spans, double t_min, double t_max);

namespace scratch_detail {
// This thread's scratch lists: lists[0, size) exist, lists[0, in_use) are on loan, in
// stack order. Trivially destructible and constant-initialised, so that the hot path
// reads it straight from the thread's TLS block (no guard, no wrapper call); the lists
// themselves are owned by a second thread_local that only grow() touches.
struct ScratchPool {
  SpanList* const* lists = nullptr;
  std::size_t size = 0;
  std::size_t in_use = 0;
};
extern constinit thread_local ScratchPool scratch_pool;
// Adds a list to this thread's pool (the first query of a thread, or a deeper tree than
// any before) and returns it: lists[size - 1].
SpanList* grow_scratch_pool();
}  // namespace scratch_detail

// A span list on loan from a per-thread pool, for the scratch lists of one query. Leases
// nest (a CSG node inside a CSG node) and end in reverse order, as scopes do; the lists
// keep their capacity, so a warm thread queries without allocating. A lease costs a few
// instructions (inline, no call once the pool is warm).
class ScratchSpans {
 public:
  ScratchSpans() {
    scratch_detail::ScratchPool& pool = scratch_detail::scratch_pool;
    list_ = pool.in_use < pool.size ? pool.lists[pool.in_use] : scratch_detail::grow_scratch_pool();
    ++pool.in_use;
    list_->clear();
  }
  ~ScratchSpans() { --scratch_detail::scratch_pool.in_use; }
  ScratchSpans(const ScratchSpans&) = delete;
  ScratchSpans& operator=(const ScratchSpans&) = delete;

  SpanList& operator*() { return *list_; }
  SpanList* operator->() { return list_; }

 private:
  SpanList* list_;
};

}  // namespace solidray
