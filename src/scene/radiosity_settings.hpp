#pragma once

namespace solidray {

// global_settings { radiosity { … } } as POV-Ray 3.7 documents it, with its defaults. How
// solidray uses each value is in render/radiosity.hpp and docs/scene-language.md.
struct RadiositySettings {
  double adc_bailout = 0.01;   // parsed; not used (see the docs)
  bool always_sample = false;  // the final pass may add samples: solidray's never does
  double brightness = 1.0;     // scales the gathered light wherever it is used
  int count = 35;              // gathering rays per new sample
  int count_pool = 0;          // count's second value (a pool of directions): parsed, not used
  double error_bound = 1.8;    // the largest error a reused sample may have
  double gray_threshold = 0;   // 0: the gathered colour as it is; 1: its grey only
  double low_error_factor = 0.5;  // error_bound × this during the pretrace
  double max_sample = -1;      // > 0: no gathering ray brings more than this brightness
  double maximum_reuse = 0.2;  // reuse radius bounds, fractions of the distance to the eye
  double minimum_reuse = 0.015;
  int nearest_count = 5;       // samples the pretrace wants around each point
  int nearest_count_max = 0;   // nearest_count's second value (adaptive pretrace): not used
  bool normal = false;         // `normal { … }` tilts the gathering hemisphere
  bool media = false;          // gathering rays see media (off: they pass media by)
  double pretrace_start = 0.08;  // the pretrace passes' block sizes, fractions of the image
  double pretrace_end = 0.04;
  int recursion_limit = 2;     // bounces of diffuse light
  bool subsurface = false;     // parsed; gathered light takes no part in subsurface transport
};

}  // namespace solidray
