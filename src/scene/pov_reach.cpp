#include "scene/pov_reach.hpp"

#include <limits>

namespace solidray {

double pov_reach(const PrimitiveDesc& primitive) {
  return std::visit(
      [](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, SphereDesc> || std::is_same_v<P, DiscDesc> || std::is_same_v<P, TorusDesc> ||
                      std::is_same_v<P, QuadricDesc> || std::is_same_v<P, SuperellipsoidDesc> ||
                      std::is_same_v<P, BlobDesc> || std::is_same_v<P, SorDesc> || std::is_same_v<P, LatheDesc> ||
                      std::is_same_v<P, PrismDesc> || std::is_same_v<P, SphereSweepDesc>)
          return pov_max_distance;
        else if constexpr (std::is_same_v<P, PlaneDesc> || std::is_same_v<P, TriangleDesc> ||
                           std::is_same_v<P, MeshDesc> || std::is_same_v<P, PolygonDesc>)
          return pov_max_distance_inclusive;
        else
          return std::numeric_limits<double>::infinity();  // no limit
      },
      primitive);
}

}  // namespace solidray
