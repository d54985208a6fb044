#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "scene/token.hpp"
#include "scene/value.hpp"

namespace solidray {

// POV-Ray's identifiers: one global scope plus one local scope per include file and macro
// call being read. Lookup is dynamic, innermost scope first (a macro sees its caller's
// locals). Values are shared so that a macro parameter can alias the caller's identifier
// (POV-Ray passes a plain identifier argument by reference).
class SymbolTable {
 public:
  SymbolTable() : scopes_(1) {}

  // Names are looked up as string_views (a token's text) without building a std::string.
  std::shared_ptr<Value> find(std::string_view name) const {
    const auto* holder = entry(HashedName{name, hash_name(name)});
    return holder ? *holder : nullptr;
  }
  // The same for an identifier token, whose name the lexer hashed (Token::name_hash).
  std::shared_ptr<Value> find(const Token& name) const {
    const auto* holder = entry(name);
    return holder ? *holder : nullptr;
  }
  // find() without taking a reference count: the holder of the value, valid until the table
  // next changes (for a look that only asks what the identifier is).
  const std::shared_ptr<Value>* entry(const Token& name) const { return entry(HashedName{name.text, name.name_hash}); }

  // #declare: changes the innermost existing identifier of that name (which may be a
  // by-reference macro parameter), or creates a global one.
  void declare(std::string_view name, Value value) {
    if (auto existing = find(name)) {
      *existing = std::move(value);
      return;
    }
    scopes_.front()[std::string(name)] = std::make_shared<Value>(std::move(value));
  }

  // #local: sets the identifier of the innermost scope, or of the scope that was innermost
  // at `depth` (scopes()): a value read from a macro call ends inside the macro's body,
  // before its #end closes its scope. An identifier the scope already has is changed in
  // place, not replaced: it may be a by-reference macro parameter, and then the caller's
  // identifier changes, as in POV-Ray (`#macro Set(P) #local P = 5; #end Set(A)` sets A).
  // One the scope lacks is created there, hiding any of an outer scope.
  void declare_local(std::string_view name, Value value) { set_in(scopes_.back(), name, std::move(value)); }
  void declare_local(std::string_view name, Value value, std::size_t depth) {
    set_in(scopes_[std::min(depth, scopes_.size()) - 1], name, std::move(value));
  }
  std::size_t scopes() const { return scopes_.size(); }

  // Binds a name in the innermost scope to an existing value (by-reference parameter).
  void bind_local(std::string_view name, std::shared_ptr<Value> value) {
    scopes_.back()[std::string(name)] = std::move(value);
  }

  // #undef: removes the innermost identifier of that name; false when there is none.
  bool undefine(std::string_view name) {
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
      if (const auto it = s->find(name); it != s->end()) {
        s->erase(it);
        return true;
      }
    }
    return false;
  }

  void push_scope() { scopes_.emplace_back(); }
  void pop_scope() {
    if (scopes_.size() > 1) scopes_.pop_back();
  }

  // An array element read as `A[i]`: the input layer hands the parser one identifier token
  // spelt "A[i]", which names the element's value here. The most recent few are kept.
  void bind_element(const std::string& name, Value value) {
    const std::uint64_t generation = ++element_generation_;
    elements_[name] = Element{std::make_shared<Value>(std::move(value)), generation};
    element_order_.emplace_back(name, generation);
    if (element_order_.size() > max_elements) {
      const auto& [old, old_generation] = element_order_.front();
      const auto it = elements_.find(old);
      if (it != elements_.end() && it->second.generation == old_generation) elements_.erase(it);
      element_order_.pop_front();
    }
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& s : scopes_)
      for (const auto& [name, value] : s) out.push_back(name);
    return out;
  }

 private:
  static constexpr std::size_t max_elements = 256;
  // A name and its hash_name, computed once: every scope is searched with the same hash.
  struct HashedName {
    std::string_view name;
    std::uint32_t hash;
  };
  // Hashing that lets a std::string key be found by a string_view or a HashedName without
  // building a std::string; all three hash alike (hash_name).
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return hash_name(s); }
    std::size_t operator()(const HashedName& h) const noexcept { return h.hash; }
  };
  struct NameEqual {
    using is_transparent = void;
    bool operator()(std::string_view a, std::string_view b) const { return a == b; }
    bool operator()(const HashedName& a, std::string_view b) const { return a.name == b; }
    bool operator()(std::string_view a, const HashedName& b) const { return a == b.name; }
  };
  template <class T>
  using NameMap = std::unordered_map<std::string, T, NameHash, NameEqual>;

  const std::shared_ptr<Value>* entry(const HashedName& name) const {
    if (!name.name.empty() && name.name.back() == ']') {
      const auto it = elements_.find(name);
      if (it != elements_.end()) return &it->second.value;
    }
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
      const auto it = s->find(name);
      if (it != s->end()) return &it->second;
    }
    return nullptr;
  }
  struct Element {
    std::shared_ptr<Value> value;
    std::uint64_t generation = 0;
  };
  using Scope = NameMap<std::shared_ptr<Value>>;
  static void set_in(Scope& scope, std::string_view name, Value value) {
    if (const auto it = scope.find(name); it != scope.end())
      *it->second = std::move(value);
    else
      scope.emplace(std::string(name), std::make_shared<Value>(std::move(value)));
  }

  std::vector<Scope> scopes_;
  NameMap<Element> elements_;
  std::deque<std::pair<std::string, std::uint64_t>> element_order_;
  std::uint64_t element_generation_ = 0;
};

}  // namespace solidray
