#pragma once

#include <cstdint>

namespace solidray::photon_flags {

// The fifth bit of ObjectAttributes::photons (beside geometry/shape.hpp's four): the shape
// is a photon target or part of one. Shading asks for it where a shadow ray crosses a
// refracting object (render/shading.cpp: with photons such a target's shadow is full).
constexpr std::uint8_t target = 16;

}  // namespace solidray::photon_flags
