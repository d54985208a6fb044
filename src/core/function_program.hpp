#pragma once
// A user-defined float function compiled for the render: POV-Ray's `function { … }` as a
// tree of operations over its arguments, evaluated by any number of threads at once (the
// program is immutable; each evaluation keeps its variables on its own stack).
//
// The scene layer compiles a function's body into one (scene/parser_function_compiler.cpp);
// isosurfaces and the `function` pattern evaluate it at points. Operations follow
// POV-Ray's function language: + − * / with the usual precedence, comparisons giving 0 or
// 1, & and | on "non-zero", ?:, select(), sum() and prod() loops, the float functions
// (sin … tanh, pow, mod, min, max, …), calls of other compiled functions, and "native"
// functions the compiler supplies (functions.inc's internal ones, such as f_sphere), and
// external ones that hold state (a pattern function's pattern, a pigment function's pigment).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace solidray {

class FunctionProgram {
 public:
  // The most variables (parameters and loop variables) one program may hold; POV-Ray's own
  // limit is 56 parameters.
  static constexpr int max_variables = 64;
  // The most arguments a call (of a program or a native function) may pass.
  static constexpr int max_arguments = 16;
  // How deeply nodes may nest, calls included (the evaluator recurses; the compiler checks
  // depth() against it).
  static constexpr int max_depth = 1000;
  // The most iterations of sum() and prod() loops, all together, in one evaluation: nested
  // loops stop there (the render must not hang on sum(i, 1, 1e9, …)).
  static constexpr long max_loop_iterations = 10'000'000;

  enum class Op : std::uint8_t {
    constant,   // value
    variable,   // vars[a]
    add, sub, mul, div,                        // a ∘ b
    neg, logical_not,                          // of a
    less, less_equal, greater, greater_equal,  // a ∘ b → 0 or 1
    equal, not_equal,                          // exactly (POV-Ray's functions have no 1e-10 tolerance, unlike scene expressions)
    logical_and, logical_or,                   // a ∘ b on "non-zero"
    ternary,                                   // a ? b : c
    select,                                    // select(a, b, c[, d]): a < 0 → b, a = 0 → c (or b), a > 0 → d (or c)
    unary,                                     // fn1(a), the function by `function`
    binary,                                    // fn2(a, b)
    sum, product,                              // vars[c] from a to b (step 1) over arguments[0], accumulated
    call,                                      // callees[c](arguments)
    native,                                    // natives[c](arguments)
    external,                                  // (*externals[c])(arguments)
  };
  enum class Unary : std::uint8_t {
    abs, acos, acosh, asin, asinh, atan, atanh, ceil, cos, cosh, degrees, exp, floor, int_, ln, log, radians,
    sin, sinh, sqrt, tan, tanh, sqr,
  };
  enum class Binary : std::uint8_t { atan2, max, min, mod, pow };

  using NativeFunction = double (*)(const double* args);
  // A function with state of its own that the compiler supplies (a pattern, a pigment's
  // component): immutable, safe to call from many threads.
  class External {
   public:
    virtual ~External() = default;
    virtual double operator()(const double* args, std::uint32_t count) const = 0;
  };

  struct Node {
    Op op = Op::constant;
    std::uint8_t function = 0;   // Unary or Binary
    std::uint8_t select_arity = 0;  // 3 or 4
    std::int32_t a = -1, b = -1, c = -1, d = -1;  // child nodes (or a variable, callee, native)
    std::uint32_t first_argument = 0, argument_count = 0;  // into arguments_ (call, native, sum, product)
    double value = 0;
  };

  // The tree: nodes, the arguments lists of calls, callees and natives, and the root.
  // Built by the compiler, then frozen.
  std::int32_t add(const Node& n);
  std::uint32_t add_arguments(std::span<const std::int32_t> nodes);
  std::int32_t add_callee(std::shared_ptr<const FunctionProgram> program);
  std::int32_t add_native(NativeFunction f);
  std::int32_t add_external(std::shared_ptr<const External> f);
  void set_root(std::int32_t root, int parameters, int variables);

  const Node& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  // How deeply the evaluation of node i recurses (1 for a leaf), calls included.
  int depth(std::int32_t i) const { return depths_[static_cast<std::size_t>(i)]; }
  // The whole program's depth.
  int depth() const { return root_ >= 0 ? depth(root_) : 0; }
  int parameter_count() const { return parameters_; }
  int variable_count() const { return variables_; }

  // The function's value for `args` (parameter_count() of them).
  double operator()(std::span<const double> args) const;
  double operator()(double x, double y, double z) const {
    const double args[3] = {x, y, z};
    return (*this)(std::span<const double>(args, 3));
  }

  // Whether the value depends on nothing but constants (then it can be folded).
  bool is_constant(std::int32_t node) const;
  // The node's value with no variables bound (for folding constant sub-trees).
  double constant_value(std::int32_t node) const;

 private:
  double at(std::int32_t i, double* vars, long& loops_left) const;
  double evaluate(std::span<const double> args, long& loops_left) const;

  std::vector<Node> nodes_;
  std::vector<int> depths_;  // per node
  std::vector<std::int32_t> arguments_;
  std::vector<std::shared_ptr<const FunctionProgram>> callees_;
  std::vector<NativeFunction> natives_;
  std::vector<std::shared_ptr<const External>> externals_;
  std::int32_t root_ = -1;
  int parameters_ = 0;
  int variables_ = 0;
};

}  // namespace solidray
