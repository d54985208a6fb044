# Fuzzing the scene language (issue 5, item 9). See scripts/fuzz and README.md.

# Every input the fuzzer ever found a bug with, replayed through the normal `solidray
# --parse-only`: each must end with status 0 or 1 — never a signal, a sanitizer report or a hang.
if(SOLIDRAY_BUILD_TESTS)
  add_test(NAME fuzz.regressions_parse_only
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regressions_test.sh $<TARGET_FILE:solidray>
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
endif()

# The libFuzzer target (clang, ASan + UBSan, coverage): build-fuzz/fuzz/solidray-fuzz-parser.
if(SOLIDRAY_FUZZ)
  add_executable(solidray-fuzz-parser parser_fuzzer.cpp)
  target_link_libraries(solidray-fuzz-parser PRIVATE solidray_scene)
  target_link_options(solidray-fuzz-parser PRIVATE -fsanitize=fuzzer)
endif()
