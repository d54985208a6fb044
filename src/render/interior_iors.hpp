#pragma once

// The iors on the two sides of a surface, as shading (shading.cpp) and photon shooting
// (photon_shooting.cpp) both take them: inline, since shade_with asks for every hit.

#include <cstddef>
#include <cstdint>

#include "render/shading.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The iors of interiors_across(inside, interior, leaving); 1 for the atmosphere.
inline void iors_across(const Scene& scene, const InteriorStack& inside, std::uint32_t interior, bool leaving,
                        double& ior_from, double& ior_to) {
  const auto [from, to] = interiors_across(inside, interior, leaving);
  ior_from = from >= 0 ? scene.interiors[std::size_t(from)].ior : 1.0;
  ior_to = to >= 0 ? scene.interiors[std::size_t(to)].ior : 1.0;
}

}  // namespace solidray
