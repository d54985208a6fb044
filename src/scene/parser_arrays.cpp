// Arrays: `array[N]…[M] { … }`, element reads `A[i][j]` and element assignment
// `#declare A[i] = …`.
//
// An element read happens in the input layer, as POV-Ray does it: an array identifier
// followed by '[' is read together with its subscripts and handed on as one identifier token
// spelt "A[2][3]", which the symbol table resolves to the element's value. So an element can
// stand wherever an identifier of its type can (`object { Parts[i] }`, `texture { T[k] }`).

#include <fmt/format.h>

#include <cmath>

#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

// At most 10⁷ elements in one array: each is an optional Value of 64 bytes, so 640 MB, made
// at the declaration (the fuzzer's `array[28888888][3]`, 1e8 allowed before, asked for 5.5 GB).
constexpr double max_array_elements = 1e7;
static_assert(sizeof(std::optional<Value>) <= 64, "update max_array_elements' memory figure");
constexpr std::size_t kept_element_tokens = 64;

}  // namespace

void Parser::store_element(ArrayValue& array, std::size_t index, Value value, const Where& at,
                           const std::string& spelling) {
  // A placeholder for an unsupported feature fits any array (it was warned about where it
  // was made, and is skipped where it is used).
  if (std::holds_alternative<UnsupportedValue>(value)) {
    array.elements[index] = std::move(value);
    return;
  }
  if (array.element_type != std::variant_npos && value.index() != array.element_type) {
    Value previous;
    for (const auto& e : array.elements)
      if (e) previous = *e;
    error(at, fmt::format("{} is an array of {}s: it cannot hold a {}", spelling.empty() ? "this" : spelling,
                          type_name(previous), type_name(value)));
  }
  array.element_type = value.index();
  array.elements[index] = std::move(value);
}

Value Parser::parse_array(TokenRef keyword) {
  auto array = std::make_shared<ArrayValue>();
  double total = 1;
  do {
    const TokenRef open = lookahead_ ? next() : next_raw();
    if (!open->is_symbol("[")) error_expected("'[' and the size of the array", open);
    const Where loc = peek().where();
    const double n = parse_float("the size of an array");
    expect("]", "the size of the array");
    if (!(n >= 1)) error(loc, fmt::format("an array size must be at least 1, not {}", n));
    // Checked before the size becomes an int (a size beyond int's range has no int value).
    total *= std::floor(n);
    if (total > max_array_elements)
      error(loc, fmt::format("the array would have more than {} elements", max_array_elements));
    array->sizes.push_back(static_cast<int>(n));
    // Raw look: a directive after `array[N]` must not run before the array is declared.
  } while (!lookahead_ && raw_peek().is_symbol("["));
  array->elements.resize(static_cast<std::size_t>(total));
  if (!lookahead_ && raw_peek().is_symbol("{")) {
    std::size_t index = 0;
    parse_array_initialiser(*array, 0, index, keyword.where());
  }
  return Value(ArrayRef(std::move(array)));
}

void Parser::parse_array_initialiser(ArrayValue& array, std::size_t dimension, std::size_t& index, const Where& at) {
  const TokenRef open = next();
  if (!open->is_symbol("{")) error_expected(fmt::format("'{{' for dimension {} of the array", dimension + 1), open);
  const int size = array.sizes[dimension];
  for (int i = 0; i < size; ++i) {
    if (i > 0) {
      // The commas between elements are optional in POV-Ray (`"a" "b"`, `<1,2> <3,4>`).
      const TokenRef sep = peek();
      if (sep->is_symbol("}"))
        error(sep.where(), fmt::format("the array initialiser has {} element{} where dimension {} has size {}", i,
                                       i == 1 ? "" : "s", dimension + 1, size));
      if (sep->is_symbol(","))
        next();
      else if (!starts_expression(sep) && !sep->is_symbol("{") && sep->kind != TokenKind::identifier)
        error_expected("',' or '}' in the array initialiser", next());
    }
    if (peek()->is_symbol("}"))
      error(peek().where(), fmt::format("the array initialiser has {} element{} where dimension {} has size {}", i,
                                        i == 1 ? "" : "s", dimension + 1, size));
    if (dimension + 1 < array.sizes.size()) {
      parse_array_initialiser(array, dimension + 1, index, at);
    } else {
      const Where element_at = peek().where();
      Value element = parse_rvalue();
      store_element(array, index++, std::move(element), element_at);
    }
  }
  accept(",");  // a trailing comma
  const TokenRef close = next();
  if (close->is_symbol("}")) return;
  if (starts_expression(close) || close->is_symbol("{"))
    error(close.where(), fmt::format("the array initialiser has more than {} element{} for dimension {}", size,
                                     size == 1 ? "" : "s", dimension + 1));
  error_expected("'}' to close the array initialiser", close);
}

std::size_t Parser::parse_subscripts(const ArrayValue& array, TokenRef name, std::string& spelling) {
  spelling = name->text;
  std::size_t flat = 0;
  for (std::size_t d = 0; d < array.sizes.size(); ++d) {
    const TokenRef open = lookahead_ ? next() : next_raw();
    if (!open->is_symbol("["))
      error(open.where(),
            fmt::format("'{}' has {} dimensions: expected '[' and the index for dimension {} but found {}", name->text,
                        array.sizes.size(), d + 1, describe(*open)));
    const Where loc = peek().where();
    const double v = parse_float("an array index");
    expect("]", "an array index");
    const double i = std::trunc(v);
    const int size = array.sizes[d];
    if (!(i >= 0 && i < size))
      error(loc, fmt::format("index {} is out of range for '{}': dimension {} has {} element{} (0 to {})", v,
                             name->text, d + 1, size, size == 1 ? "" : "s", size - 1));
    flat = flat * static_cast<std::size_t>(size) + static_cast<std::size_t>(i);
    spelling += fmt::format("[{}]", static_cast<long>(i));
  }
  return flat;
}

TokenRef Parser::array_element_token(TokenRef name, const ArrayValue& array) {
  std::string spelling;
  const std::size_t index = parse_subscripts(array, name, spelling);
  const auto& element = array.elements[index];
  if (!element) error(name.where(), fmt::format("array element {} is used before it is given a value", spelling));
  symbols_.bind_element(spelling, *element);
  element_tokens_.push_back(std::move(spelling));
  if (element_tokens_.size() > kept_element_tokens) element_tokens_.pop_front();
  TokenRef token = name;  // at the name's position, for diagnostics
  token.token.text = std::string_view(element_tokens_.back());
  token.token.name_hash = hash_name(token.token.text);
  token.token.reserved = false;  // "Name[i]" is no reserved word, whatever Name is
  return token;
}

void Parser::assign_array_element(TokenRef name) {
  auto slot = symbols_.find(name->text);
  if (!slot) error_undefined(name);
  const auto* ref = std::get_if<ArrayRef>(slot.get());
  if (!ref) error(name.where(), fmt::format("'{}' is a {}, not an array", name->text, type_name(*slot)));
  std::string spelling;
  std::size_t index = 0;
  {
    const ArrayRef held = *ref;  // the index expressions may change the identifier
    index = parse_subscripts(*held, name, spelling);
  }
  expect("=", "{}", spelling);
  // As for #declare: a directive right after the value runs after the element is stored.
  const int outer_defer = defer_directives_;
  defer_directives_ = 1;
  Value value;
  try {
    value = parse_rvalue();
  } catch (...) {
    defer_directives_ = outer_defer;
    throw;
  }
  defer_directives_ = outer_defer;
  slot = symbols_.find(name->text);
  auto* array = slot ? std::get_if<ArrayRef>(slot.get()) : nullptr;
  if (!array || index >= (*array)->elements.size())
    error(name.where(), fmt::format("'{}' changed while {} was being assigned", name->text, spelling));
  if (array->use_count() > 1) *array = std::make_shared<ArrayValue>(**array);  // copy on write
  store_element(**array, index, std::move(value), name.where(), spelling);
}

bool Parser::element_defined(TokenRef name) {
  const auto slot = symbols_.find(name->text);
  const auto* ref = slot ? std::get_if<ArrayRef>(slot.get()) : nullptr;
  if (!ref) {
    if (!slot) error_undefined(name);
    error(name.where(), fmt::format("'{}' is a {}, not an array", name->text, type_name(*slot)));
  }
  const ArrayRef held = *ref;
  std::string spelling;
  return held->elements[parse_subscripts(*held, name, spelling)].has_value();
}

}  // namespace solidray
