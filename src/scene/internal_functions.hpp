#pragma once
// functions.inc's internal functions (`#declare f_sphere = function { internal(61) }`), the
// ones solidray evaluates. Each formula was checked against POV-Ray 3.7's values at sample
// points (#debug); the noise is solidray's own (scene/noise.hpp), like its noise patterns.

#include "core/function_program.hpp"

namespace solidray {

struct InternalFunction {
  int number;      // N of internal(N)
  const char* name;  // functions.inc's name
  int parameters;  // x, y, z and the extra ones
  FunctionProgram::NativeFunction evaluate;
};

// The internal function numbered N, or null if solidray does not evaluate it.
const InternalFunction* internal_function(int number);

}  // namespace solidray
