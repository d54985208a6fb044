#pragma once

// Small function programs of x, y, z built by hand for the geometry tests (the compiler
// that builds them from POV-Ray's syntax is the scene layer's): isosurface and parametric.

#include <memory>

#include "core/function_program.hpp"

namespace solidray {

// Small programs of x, y, z built by hand (the compiler is the scene layer's).
struct ProgramBuilder {
  using Op = FunctionProgram::Op;
  std::shared_ptr<FunctionProgram> p = std::make_shared<FunctionProgram>();
  std::int32_t var(int i) {
    FunctionProgram::Node n;
    n.op = Op::variable;
    n.a = i;
    return p->add(n);
  }
  std::int32_t constant(double v) {
    FunctionProgram::Node n;
    n.value = v;
    return p->add(n);
  }
  std::int32_t op(Op o, std::int32_t a, std::int32_t b = -1) {
    FunctionProgram::Node n;
    n.op = o;
    n.a = a;
    n.b = b;
    return p->add(n);
  }
  std::int32_t unary(FunctionProgram::Unary f, std::int32_t a) {
    FunctionProgram::Node n;
    n.op = Op::unary;
    n.function = static_cast<std::uint8_t>(f);
    n.a = a;
    return p->add(n);
  }
  std::int32_t square(std::int32_t a) { return op(Op::mul, a, a); }
  std::int32_t radius() { return unary(FunctionProgram::Unary::sqrt, op(Op::add, op(Op::add, square(var(0)), square(var(1))), square(var(2)))); }
  std::shared_ptr<const FunctionProgram> done(std::int32_t root) {
    p->set_root(root, 3, 3);
    return p;
  }
};

}  // namespace solidray
