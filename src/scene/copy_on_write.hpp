#pragma once

// A value that may be absent (like std::optional<T>) whose storage copies share until one of
// them is changed. Copying costs one pointer and a reference count, not a T: an object
// description copied whole (`object { Golf_Ball }`, 301 objects) no longer writes 1.8 KB of
// texture per object into fresh memory.
//
// Invariant: every CopyOnWrite sharing one T sees the same value. Reads (the const
// accessors) never copy; every non-const accessor first makes the storage this one's own
// (clones the T when another CopyOnWrite shares it), so that a change is seen only here.
// A reference from a non-const accessor stays this value's own until this value is copied:
// do not keep it across a copy of the value and then write through it.

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace solidray {

template <class T>
class CopyOnWrite {
 public:
  CopyOnWrite() = default;
  CopyOnWrite(std::nullopt_t) {}  // NOLINT: as std::optional
  CopyOnWrite(T value) : p_(make(std::move(value))) {}  // NOLINT: as std::optional

  // A new value; its storage is reused when no other copy shares it.
  CopyOnWrite& operator=(T value) {
    if (p_ && p_.use_count() == 1)
      *p_ = std::move(value);
    else
      p_ = make(std::move(value));
    return *this;
  }
  CopyOnWrite& operator=(std::nullopt_t) {
    p_.reset();
    return *this;
  }

  bool has_value() const { return p_ != nullptr; }
  explicit operator bool() const { return has_value(); }
  void reset() { p_.reset(); }

  const T& operator*() const { return *p_; }
  const T* operator->() const { return p_.get(); }
  T& operator*() { return mutate(); }
  T* operator->() { return &mutate(); }

  // The value, made this one's own first (requires has_value()).
  T& mutate() {
    if (p_.use_count() > 1) p_ = make(std::as_const(*p_));
    return *p_;
  }

  // Whether the two share one storage (both absent counts as not sharing).
  bool shares_with(const CopyOnWrite& other) const { return p_ && p_ == other.p_; }

 private:
  template <class V>
  static std::shared_ptr<T> make(V&& value) {
    return std::make_shared<T>(std::forward<V>(value));
  }

  std::shared_ptr<T> p_;
};

// A vector whose copies share their elements until one of them is changed (the children of
// a CSG object: `object { Golf_Ball }` copies one pointer, not 301 objects). Reading is
// through the const members; every change goes through push_back or mutate(), which first
// make the elements this vector's own. T may be incomplete where the vector is declared.
template <class T>
class CopyOnWriteVector {
 public:
  CopyOnWriteVector() = default;
  CopyOnWriteVector(std::initializer_list<T> items) {
    if (items.size() > 0) p_ = std::make_shared<std::vector<T>>(items);
  }

  std::size_t size() const { return p_ ? p_->size() : 0; }
  bool empty() const { return size() == 0; }
  const T& operator[](std::size_t i) const { return (*p_)[i]; }
  const T* begin() const { return p_ ? p_->data() : nullptr; }
  const T* end() const { return p_ ? p_->data() + p_->size() : nullptr; }

  void push_back(const T& item) { mutate().push_back(item); }
  void push_back(T&& item) { mutate().push_back(std::move(item)); }
  // The elements, made this vector's own first.
  std::vector<T>& mutate() {
    if (!p_)
      p_ = std::make_shared<std::vector<T>>();
    else if (p_.use_count() > 1)
      p_ = std::make_shared<std::vector<T>>(std::as_const(*p_));
    return *p_;
  }

  bool shares_with(const CopyOnWriteVector& other) const { return p_ && p_ == other.p_; }

 private:
  std::shared_ptr<std::vector<T>> p_;
};

}  // namespace solidray
