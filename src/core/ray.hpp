#pragma once

#include "core/vec3.hpp"

namespace solidray {

// The ray p + t·v. The direction is not required to be unit length: rays taken into an
// object's space keep the parameter t of the world-space ray, so hits compare directly.
struct Ray {
  Vec3 origin;
  Vec3 direction;

  constexpr Vec3 at(double t) const { return origin + t * direction; }
};

}  // namespace solidray
