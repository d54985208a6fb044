#include "scene/material.hpp"

#include <cmath>

namespace solidray {

ColorFT Pigment::at(const Vec3& world_point) const {
  switch (kind) {
    case Kind::solid:
      return colors[0];
    case Kind::checker: {
      const Vec3 p = world_from_pattern.inverse_point(world_point);
      // The small bias keeps points exactly on a cell boundary (a floor at y = 0) on one
      // side consistently, as POV-Ray does with its 1e-10 epsilon.
      constexpr double eps = 1e-10;
      const long long sum = static_cast<long long>(std::floor(p.x + eps)) +
                            static_cast<long long>(std::floor(p.y + eps)) +
                            static_cast<long long>(std::floor(p.z + eps));
      return colors[(sum & 1) ? 1 : 0];
    }
  }
  return colors[0];
}

bool Pigment::can_transmit() const {
  for (const ColorFT& c : colors)
    if (c.filter > 0 || c.transmit > 0) return true;
  return false;
}

}  // namespace solidray
