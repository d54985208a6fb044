#include "core/function_program.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace solidray {

namespace {

double apply(FunctionProgram::Unary f, double a) {
  using U = FunctionProgram::Unary;
  switch (f) {
    case U::abs: return std::abs(a);
    case U::acos: return std::acos(a);
    case U::acosh: return std::acosh(a);
    case U::asin: return std::asin(a);
    case U::asinh: return std::asinh(a);
    case U::atan: return std::atan(a);
    case U::atanh: return std::atanh(a);
    case U::ceil: return std::ceil(a);
    case U::cos: return std::cos(a);
    case U::cosh: return std::cosh(a);
    case U::degrees: return a * (180.0 / std::numbers::pi);
    case U::exp: return std::exp(a);
    case U::floor: return std::floor(a);
    case U::int_: return std::trunc(a);
    case U::ln: return std::log(a);
    case U::log: return std::log10(a);
    case U::radians: return a * (std::numbers::pi / 180.0);
    case U::sin: return std::sin(a);
    case U::sinh: return std::sinh(a);
    case U::sqrt: return std::sqrt(a);
    case U::tan: return std::tan(a);
    case U::tanh: return std::tanh(a);
    case U::sqr: return a * a;
  }
  return 0;
}

double apply(FunctionProgram::Binary f, double a, double b) {
  using B = FunctionProgram::Binary;
  switch (f) {
    case B::atan2: return std::atan2(a, b);
    case B::max: return std::max(a, b);
    case B::min: return std::min(a, b);
    case B::mod: return std::fmod(a, b);
    case B::pow: return std::pow(a, b);
  }
  return 0;
}

}  // namespace

std::int32_t FunctionProgram::add(const Node& n) {
  int depth = 0;
  for (std::int32_t child : {n.a, n.b, n.c, n.d})
    if (child >= 0 && n.op != Op::variable && n.op != Op::call && n.op != Op::native && n.op != Op::external &&
        !((n.op == Op::sum || n.op == Op::product) && child == n.c))
      depth = std::max(depth, depths_[static_cast<std::size_t>(child)]);
  for (std::uint32_t k = 0; k < n.argument_count; ++k)
    depth = std::max(depth, depths_[static_cast<std::size_t>(arguments_[n.first_argument + k])]);
  if (n.op == Op::call) depth = std::max(depth, callees_[static_cast<std::size_t>(n.c)]->depth() + 1);
  depths_.push_back(depth + 1);
  nodes_.push_back(n);
  return static_cast<std::int32_t>(nodes_.size() - 1);
}

std::uint32_t FunctionProgram::add_arguments(std::span<const std::int32_t> nodes) {
  const auto first = static_cast<std::uint32_t>(arguments_.size());
  arguments_.insert(arguments_.end(), nodes.begin(), nodes.end());
  return first;
}

std::int32_t FunctionProgram::add_callee(std::shared_ptr<const FunctionProgram> program) {
  callees_.push_back(std::move(program));
  return static_cast<std::int32_t>(callees_.size() - 1);
}

std::int32_t FunctionProgram::add_external(std::shared_ptr<const External> f) {
  externals_.push_back(std::move(f));
  return static_cast<std::int32_t>(externals_.size() - 1);
}

std::int32_t FunctionProgram::add_native(NativeFunction f) {
  natives_.push_back(f);
  return static_cast<std::int32_t>(natives_.size() - 1);
}

void FunctionProgram::set_root(std::int32_t root, int parameters, int variables) {
  if (variables > max_variables || parameters > variables)
    throw std::invalid_argument("a function program holds too many variables");
  root_ = root;
  parameters_ = parameters;
  variables_ = variables;
}

double FunctionProgram::operator()(std::span<const double> args) const {
  long loops_left = max_loop_iterations;
  return evaluate(args, loops_left);
}

double FunctionProgram::evaluate(std::span<const double> args, long& loops_left) const {
  double vars[max_variables];
  const std::size_t n = std::min<std::size_t>(args.size(), static_cast<std::size_t>(parameters_));
  for (std::size_t i = 0; i < n; ++i) vars[i] = args[i];
  for (std::size_t i = n; i < static_cast<std::size_t>(variables_); ++i) vars[i] = 0;
  return at(root_, vars, loops_left);
}

bool FunctionProgram::is_constant(std::int32_t i) const {
  const Node& n = node(i);
  switch (n.op) {
    case Op::constant:
      return true;
    case Op::variable:
    case Op::call:
    case Op::native:
    case Op::external:
    case Op::sum:
    case Op::product:
      return false;
    default:
      break;
  }
  for (std::int32_t child : {n.a, n.b, n.c, n.d})
    if (child >= 0 && !is_constant(child)) return false;
  return true;
}

double FunctionProgram::constant_value(std::int32_t node) const {
  double vars[1] = {0};
  long loops_left = max_loop_iterations;
  return at(node, vars, loops_left);
}

double FunctionProgram::at(std::int32_t i, double* vars, long& loops_left) const {
  const Node& n = nodes_[static_cast<std::size_t>(i)];
  switch (n.op) {
    case Op::constant: return n.value;
    case Op::variable: return vars[n.a];
    case Op::add: return at(n.a, vars, loops_left) + at(n.b, vars, loops_left);
    case Op::sub: return at(n.a, vars, loops_left) - at(n.b, vars, loops_left);
    case Op::mul: return at(n.a, vars, loops_left) * at(n.b, vars, loops_left);
    case Op::div: return at(n.a, vars, loops_left) / at(n.b, vars, loops_left);
    case Op::neg: return -at(n.a, vars, loops_left);
    case Op::logical_not: return at(n.a, vars, loops_left) == 0 ? 1 : 0;
    case Op::less: return at(n.a, vars, loops_left) < at(n.b, vars, loops_left) ? 1 : 0;
    case Op::less_equal: return at(n.a, vars, loops_left) <= at(n.b, vars, loops_left) ? 1 : 0;
    case Op::greater: return at(n.a, vars, loops_left) > at(n.b, vars, loops_left) ? 1 : 0;
    case Op::greater_equal: return at(n.a, vars, loops_left) >= at(n.b, vars, loops_left) ? 1 : 0;
    case Op::equal: return at(n.a, vars, loops_left) == at(n.b, vars, loops_left) ? 1 : 0;
    case Op::not_equal: return at(n.a, vars, loops_left) != at(n.b, vars, loops_left) ? 1 : 0;
    case Op::logical_and: return at(n.a, vars, loops_left) != 0 && at(n.b, vars, loops_left) != 0 ? 1 : 0;
    case Op::logical_or: return at(n.a, vars, loops_left) != 0 || at(n.b, vars, loops_left) != 0 ? 1 : 0;
    case Op::ternary: return at(n.a, vars, loops_left) != 0 ? at(n.b, vars, loops_left) : at(n.c, vars, loops_left);
    case Op::select: {
      const double a = at(n.a, vars, loops_left);
      if (n.select_arity == 3) return a < 0 ? at(n.b, vars, loops_left) : at(n.c, vars, loops_left);
      return a < 0 ? at(n.b, vars, loops_left) : a == 0 ? at(n.c, vars, loops_left) : at(n.d, vars, loops_left);
    }
    case Op::unary: return apply(static_cast<Unary>(n.function), at(n.a, vars, loops_left));
    case Op::binary: return apply(static_cast<Binary>(n.function), at(n.a, vars, loops_left), at(n.b, vars, loops_left));
    case Op::sum:
    case Op::product: {
      // POV-Ray's sum(i, from, to, body): i steps by one from `from` while i ≤ `to`. The
      // bounds are read once; the loop variable is a slot of its own (c).
      const double from = at(n.a, vars, loops_left), to = at(n.b, vars, loops_left);
      const std::int32_t body = arguments_[n.first_argument];
      double total = n.op == Op::sum ? 0.0 : 1.0;
      // Bounded (max_loop_iterations for the whole evaluation): a body is cheap, but not 10⁹
      // times a point.
      for (double k = from; k <= to && loops_left > 0; k += 1, --loops_left) {
        vars[n.c] = k;
        const double v = at(body, vars, loops_left);
        total = n.op == Op::sum ? total + v : total * v;
      }
      return total;
    }
    case Op::call:
    case Op::native:
    case Op::external: {
      double args[max_arguments];
      for (std::uint32_t k = 0; k < n.argument_count; ++k) args[k] = at(arguments_[n.first_argument + k], vars, loops_left);
      if (n.op == Op::native) return natives_[static_cast<std::size_t>(n.c)](args);
      if (n.op == Op::external) return (*externals_[static_cast<std::size_t>(n.c)])(args, n.argument_count);
      return callees_[static_cast<std::size_t>(n.c)]->evaluate(std::span<const double>(args, n.argument_count), loops_left);
    }
  }
  return 0;
}

}  // namespace solidray
