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

// The ior ratio n_to / n_from that a Fresnel reflection at a surface of `interior` takes,
// from the iors of iors_across — as POV-Ray 3.7 takes it, which differs from the refraction
// in one case: a ray that leaves the innermost of two or more interiors it is inside (a
// glass inside a clear sphere, or a glass seen by a camera inside a room's hollow box) is
// given the ior of that same interior on both sides, ratio 1, so that the surface reflects
// nothing back inside (Fresnel's reflectance at ratio 1 is 0 at every angle), while the ray
// still refracts into the interior below. Measured with 16-bit linear renders of a glass
// slab at normal incidence (reflection { 0, 1 fresnel }): alone it reflects 0.04 inside, as
// physics says; inside a clear sphere of ior 1, 1.2 or 2 (or within two nested spheres)
// nothing, while its outer surface reflects the right amount for the sphere's ior and the
// refracted directions stay right. Leaving an interior that is not the innermost takes
// ior(innermost) / ior(left), which iors_across already gives; so does leaving the only one.
inline double fresnel_ior_ratio(const InteriorStack& inside, std::uint32_t interior, bool leaving, double ior_from,
                                double ior_to) {
  if (leaving && inside.size > 1 && inside.ids[inside.size - 1] == interior) [[unlikely]]
    return 1.0;
  return ior_to / ior_from;
}

}  // namespace solidray
