#pragma once

// The values of the scene language: what an expression evaluates to and what an identifier
// can hold.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/color.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "scene/material.hpp"
#include "scene/scene_description.hpp"
#include "scene/token.hpp"

namespace solidray {

// A float, a vector of 2 to 5 components, or a colour (five components: red, green, blue,
// filter, transmit). Arithmetic mixes them the way POV-Ray does: a float is promoted to every
// component, and anything combined with a colour is a colour.
struct Numeric {
  enum class Kind : std::uint8_t { scalar, vector, color };
  Kind kind = Kind::scalar;
  int size = 1;  // components in use: 1 for a float, 2–5 for a vector, 5 for a colour
  std::array<double, 5> c{};

  static Numeric scalar(double v) { return Numeric{Kind::scalar, 1, {v, 0, 0, 0, 0}}; }
  static Numeric vector(const Vec3& v) { return Numeric{Kind::vector, 3, {v.x, v.y, v.z, 0, 0}}; }
  static Numeric color(const ColorFT& col) {
    return Numeric{Kind::color, 5, {col.rgb.r, col.rgb.g, col.rgb.b, col.filter, col.transmit}};
  }

  bool is_scalar() const { return kind == Kind::scalar; }
  double value() const { return c[0]; }
  // Component i of the value read as a vector: a float fills every component, missing
  // components of a short vector are 0.
  double component(int i) const { return kind == Kind::scalar ? c[0] : (i < size ? c[i] : 0.0); }
  Vec3 as_vec3() const { return {component(0), component(1), component(2)}; }
  ColorFT as_color() const;
};

// A macro: its parameters and where its body starts in the file that defined it.
class TokenSource;
struct MacroDef {
  std::string name;
  std::vector<std::string> params;
  const TokenSource* file = nullptr;  // alive for the whole parse
  TextPos body_begin = 0;             // where the body is lexed from: just after the parameters
  SourceLoc loc;
};

struct FunctionDef;  // below: it keeps values
class Spline;        // scene/spline.hpp

// An object statement evaluated: a shape or a light (POV-Ray lets both be declared and
// reused with `object { Name }`).
using SceneObject = std::variant<ObjectDesc, LightDesc>;

// The placeholder a declaration of a not-yet-supported feature holds, so that using it later
// is silently skipped (the warning was given at the declaration).
struct UnsupportedValue {
  std::string feature;
  // A user-defined function or spline: what calling it returns in place of its value (1: a
  // float, 3: a vector, 5: a colour).
  int call_components = 1;
};

// Large values are held through shared immutable pointers, so that a Value stays small
// (the evaluator keeps many on the stack) and copying one is cheap.
template <class T>
using Shared = std::shared_ptr<const T>;

struct ArrayValue;

// Arrays are the one mutable value (`#declare A[i] = …`): held through a non-const pointer
// and copied on write when shared (`#declare B = A;` copies, as in POV-Ray).
using ArrayRef = std::shared_ptr<ArrayValue>;

using Value = std::variant<Numeric, std::string, Shared<SceneObject>, Shared<Pigment>, Shared<Finish>, Shared<Texture>,
                           Shared<Transform>, Shared<CameraDesc>, Shared<MacroDef>, Shared<FunctionDef>, Shared<Spline>,
                           UnsupportedValue, ArrayRef, Shared<Interior>, Shared<Material>, Shared<ColorMap>,
                           Shared<PigmentMap>, Shared<Normal>, Shared<SkySphereDesc>, Shared<FogDesc>, Shared<Media>,
                           Shared<RainbowDesc>>;

// A user-defined float function, `function (a, b) { a * b }` (`function { … }` takes x, y
// and z): its parameters and where its body starts. A call evaluates the body's expression
// with the parameters bound, at the call (see Parser::call_function).
struct FunctionDef {
  std::vector<std::string> params;
  const TokenSource* file = nullptr;  // alive for the whole parse
  TextPos body_begin = 0;             // just after the body's '{'
  SourceLoc loc;
  // The identifiers the body names, with their values at the declaration (POV-Ray compiles
  // a function there): bound again at each call.
  std::vector<std::pair<std::string, std::shared_ptr<Value>>> captured;
  // The coordinate names (x, y, z, u, v) the body uses that are no parameter: the parameter
  // each stands for (u for a parameter x, …), or −1 where it is 0 (coordinate_parameter).
  std::vector<std::pair<std::string, int>> coordinates;
  // functions.inc's `function { internal(N) }`: N (its parameters are the internal
  // function's own), else −1.
  int internal = -1;
  // `function { pigment { … } }`: the pigment, whose colour at (x, y, z) a call gives (file
  // is then null: there is no body to read).
  std::shared_ptr<const Pigment> pigment;
  // `function { spline { … } }` (of t) and `function { transform { … } }` (of x, y, z): their
  // vector values, the spline's at t and the point transformed (file null, as for pigments).
  std::shared_ptr<const Spline> spline;
  std::shared_ptr<const Transform> transform;
  // The body compiled for the render, at the first use that needs it (parse-time calls
  // read the body instead, when there is one: a `function { pattern { … } }` has only its
  // program). Set once, during the single-threaded parse.
  mutable std::shared_ptr<const FunctionProgram> compiled;
};

// `array[N][M]…`: its sizes and its elements in row-major order; an element never given a
// value is empty.
struct ArrayValue {
  std::vector<int> sizes;
  std::vector<std::optional<Value>> elements;
  // Value::index() of the elements: an array holds one type, set by its first element (a
  // float, vector and colour are all numbers); npos while it has none.
  std::size_t element_type = std::variant_npos;
};

template <class T>
inline constexpr bool is_inline_value =
    std::is_same_v<T, Numeric> || std::is_same_v<T, std::string> || std::is_same_v<T, UnsupportedValue>;

// The value as a T, or null when it holds something else.
template <class T>
const T* value_as(const Value& v) {
  if constexpr (is_inline_value<T>) {
    return std::get_if<T>(&v);
  } else if constexpr (std::is_same_v<T, ArrayValue>) {
    const auto* p = std::get_if<ArrayRef>(&v);
    return p ? p->get() : nullptr;
  } else {
    const auto* p = std::get_if<Shared<T>>(&v);
    return p ? p->get() : nullptr;
  }
}

template <class T>
Value make_value(T x) {
  if constexpr (is_inline_value<T>)
    return Value(std::move(x));
  else
    return Value(std::make_shared<const T>(std::move(x)));
}

// "float", "vector", "colour", "string", "object", "pigment", … for messages.
std::string_view type_name(const Value& v);

}  // namespace solidray
