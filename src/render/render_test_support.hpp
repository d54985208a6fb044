#pragma once
// Helpers shared by the renderer's tests: a render on a given number of threads, and the
// check every feature's test makes that one and two threads give the same bytes (DESIGN.md,
// determinism: no sample may depend on which thread drew it or in what order).

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <string>

#include "render/renderer.hpp"

namespace solidray {

// The film of a render of `scene` with oneTBB limited to `threads` threads.
inline Film render_on_threads(int threads, const Scene& scene, const RenderOptions& options) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  return render(scene, options).film;
}

// Renders on one thread and on two, expects the two films to hold the same bytes (colours,
// and with alpha output the background shares) and returns the one-thread film. `what` names
// the case in a failure.
inline Film render_same_on_one_and_two_threads(const Scene& scene, const RenderOptions& options,
                                               const std::string& what = "") {
  Film one = render_on_threads(1, scene, options);
  const Film two = render_on_threads(2, scene, options);
  EXPECT_EQ(one.pixels.size(), two.pixels.size()) << what;
  EXPECT_EQ(one.background_share.size(), two.background_share.size()) << what;
  // (memcmp only on vectors that hold something: an empty one's data() may be null, which
  // memcmp must not be given even for no bytes — UBSan stops on it.)
  if (one.pixels.size() == two.pixels.size() && !one.pixels.empty()) {
    EXPECT_EQ(0, std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(Color))) << what;
  }
  if (one.background_share.size() == two.background_share.size() && !one.background_share.empty()) {
    EXPECT_EQ(0, std::memcmp(one.background_share.data(), two.background_share.data(),
                             one.background_share.size() * sizeof(double)))
        << what;
  }
  return one;
}

}  // namespace solidray
