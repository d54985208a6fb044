// libFuzzer target over the whole pipeline: the scene language, the scene builder and the
// renderer (every shape's intersection, CSG, shading, textures, media, photons, radiosity).
//
// Each input is a scene text, parsed with the parser fuzzer's small limits and, when it
// parses, built and rendered at 8×6 pixels (six packets of camera rays) on one thread.
// Rendering is where degenerate geometry a scene may describe (zero radii, coincident
// points, huge or tiny values, NaN from arithmetic) meets the solvers and the shading: a
// scene error or a std::runtime_error from the render is an ordinary outcome (exit status 1
// in `solidray`); a crash, a sanitizer report, a hang or running out of memory is a bug.
// The image is small so that a scene's cost is mostly its per-scene work (photons,
// radiosity's pretrace) and a few rays. See scripts/fuzz (--target render).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include <oneapi/tbb/global_control.h>

#include "render/renderer.hpp"
#include "scene/parser.hpp"
#include "scene/scene.hpp"

namespace {

constexpr int kWidth = 8, kHeight = 6;

solidray::ParseOptions fuzz_options() {
  solidray::ParseOptions options;
  // As parser_fuzzer.cpp: a runaway #while/#for stops after 10⁴ iterations in all.
  options.max_iterations = 10'000;
  options.image_width = kWidth;
  options.image_height = kHeight;
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const solidray::ParseOptions options = fuzz_options();
  // One render thread: a report then names the input's own path, and runs repeat exactly.
  static const oneapi::tbb::global_control one_thread(oneapi::tbb::global_control::max_allowed_parallelism, 1);
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const solidray::SceneDescription description = solidray::parse_scene_text("fuzz.pov", text, options);
    const solidray::Scene scene = solidray::build_scene(description);
    solidray::RenderOptions render_options;
    render_options.width = kWidth;
    render_options.height = kHeight;
    const solidray::RenderResult result = solidray::render(scene, render_options);
    (void)result;
  } catch (const std::exception&) {
    // A scene error (InputError) or a failed render: `solidray` exits with status 1.
  }
  return 0;
}
