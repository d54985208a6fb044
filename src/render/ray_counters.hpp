#pragma once

#include <cstdint>

namespace solidray {

// Rays traced, by kind. Each thread counts into its own copy; the copies are summed at
// the end, so counting costs no synchronisation.
struct RayCounters {
  std::uint64_t camera = 0;
  std::uint64_t shadow = 0;
  std::uint64_t reflected = 0;    // mirror rays, including total internal reflection
  std::uint64_t transmitted = 0;  // rays through filter/transmit surfaces, refracted or not
  std::uint64_t radiosity = 0;    // radiosity's gathering rays (pretrace and final pass)

  RayCounters& operator+=(const RayCounters& o) {
    camera += o.camera;
    shadow += o.shadow;
    reflected += o.reflected;
    transmitted += o.transmitted;
    radiosity += o.radiosity;
    return *this;
  }
  std::uint64_t total() const { return camera + shadow + reflected + transmitted + radiosity; }
};

}  // namespace solidray
