# Fuzzing the scene language (issue 5, item 9). See scripts/fuzz and README.md.

# Every input the fuzzer ever found a bug with, replayed through the normal `solidray
# --parse-only`: each must end with status 0 or 1 — never a signal, a sanitizer report or a hang.
if(SOLIDRAY_BUILD_TESTS)
  add_test(NAME fuzz.regressions_parse_only
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regressions_test.sh $<TARGET_FILE:solidray>
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
  # The same inputs rendered at 8×6 (what the render fuzzer found is among them).
  add_test(NAME fuzz.regressions_render
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regressions_test.sh $<TARGET_FILE:solidray>
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions --render)
endif()

# The libFuzzer targets (clang, ASan + UBSan, coverage): build-fuzz/fuzz/solidray-fuzz-parser,
# and the same over the whole pipeline, rendering each scene that builds at 8×6 on one
# thread, build-fuzz/fuzz/solidray-fuzz-render (scripts/fuzz --target render).
if(SOLIDRAY_FUZZ)
  add_executable(solidray-fuzz-parser parser_fuzzer.cpp)
  target_link_libraries(solidray-fuzz-parser PRIVATE solidray_scene)
  target_link_options(solidray-fuzz-parser PRIVATE -fsanitize=fuzzer)
  add_executable(solidray-fuzz-render render_fuzzer.cpp)
  target_link_libraries(solidray-fuzz-render PRIVATE solidray_render TBB::tbb)
  target_link_options(solidray-fuzz-render PRIVATE -fsanitize=fuzzer)
endif()
