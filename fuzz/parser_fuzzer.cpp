// libFuzzer target over the scene language: lexer, parser/evaluator and scene builder.
//
// Each input is a scene text. It is parsed with small limits (so that loops and recursion end
// quickly) and, when it parses, built (shapes, Embree scene) but not rendered. A scene error is
// an ordinary outcome (an exception, exit status 1 in `solidray --parse-only`); a crash, a
// sanitizer report, a hang or running out of memory is a bug. See scripts/fuzz, which runs it
// in an empty folder (relative #include paths resolve against the current folder).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "scene/parser.hpp"
#include "scene/scene.hpp"

namespace {

solidray::ParseOptions fuzz_options() {
  solidray::ParseOptions options;
  // #while/#for iterations in all: a runaway loop stops quickly. (10⁵ iterations that each
  // declare a sphere take over 10 s to parse and build under ASan; 10⁴ take about 1 s.)
  options.max_iterations = 10'000;
  options.image_width = 64;
  options.image_height = 48;
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const solidray::ParseOptions options = fuzz_options();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const solidray::SceneDescription description = solidray::parse_scene_text("fuzz.pov", text, options);
    const solidray::Scene scene = solidray::build_scene(description);
    (void)scene;
  } catch (const std::exception&) {
    // A scene error (InputError) or any other reported failure: `solidray` exits with status 1.
  }
  return 0;
}
