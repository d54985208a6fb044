cmake_minimum_required(VERSION 3.25)
project(solidray VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOLIDRAY_BUILD_TESTS "Build the test suite" ON)
option(SOLIDRAY_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
# scripts/test-sanitizers: every library, program and test built with ASan + UBSan (build-asan/).
option(SOLIDRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# scripts/fuzz: the libFuzzer target fuzz/solidray-fuzz-parser (clang only; build-fuzz/).
option(SOLIDRAY_FUZZ "Build the libFuzzer target over the scene language (needs clang)" OFF)

# Every shared library costs each start of the program its symbol relocations and page
# faults in the dynamic loader (docs/performance.md). Debian's libpng-dev also ships a static
# archive built as position-independent code: where it exists FindPNG is pointed at it, so
# PNG::PNG links statically. (zlib1g-dev's libz.a is not PIC and cannot go into the PIE
# executable; Embree, oneTBB, fmt, tinyobjloader and OpenEXR come only as shared libraries,
# and OpenEXR is loaded on demand instead: src/image/exr_io.cpp.)
option(SOLIDRAY_STATIC_PNG "Link libpng from its static archive when present" ON)
if(SOLIDRAY_STATIC_PNG)
  find_library(SOLIDRAY_PNG_ARCHIVE NAMES libpng16.a libpng.a)
  if(SOLIDRAY_PNG_ARCHIVE)
    # Normal variables over FindPNG's cache entries (policy CMP0125); its imported target
    # takes the *_RELEASE location first.
    set(PNG_LIBRARY ${SOLIDRAY_PNG_ARCHIVE})
    set(PNG_LIBRARY_RELEASE ${SOLIDRAY_PNG_ARCHIVE})
  endif()
endif()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)  # Debian: libjpeg-dev (libjpeg-turbo; image_map, height_field)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(tinyobjloader REQUIRED)  # Debian: libtinyobjloader-dev (obj_mesh)
# Debian: libopenexr-dev (linear HDR output and the depth AOV). Its config looks for the
# optional PyImath library and says so; that message is harmless.
find_package(OpenEXR 3 REQUIRED CONFIG)

# Partial aggregate initialisation (`ObjectDesc{SphereDesc{…}}`) is idiomatic here.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# Nothing here reads errno after a math function (only after file I/O), so sqrt and its kin
# need not keep errno: sqrt is then one instruction, not one plus a compare and a call for
# negative arguments. Every value stays the same (the images are identical bit for bit);
# callgrind counts 1.1–2.1% fewer instructions on the bench scenes (docs/performance.md).
add_compile_options(-fno-math-errno)

# Sanitizers: a finding stops the program (no recovery), so a test or the fuzzer fails on it.
if(SOLIDRAY_FUZZ OR SOLIDRAY_SANITIZE)
  set(solidray_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${solidray_sanitizers})
  add_link_options(${solidray_sanitizers})
endif()
if(SOLIDRAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOLIDRAY_FUZZ needs clang (configure with CXX=clang++, see scripts/fuzz)")
  endif()
  # Coverage instrumentation everywhere; the fuzz target alone links libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Where the standard POV-Ray include files live (Debian's povray-includes).
set(SOLIDRAY_POVRAY_INCLUDE_DIR "/usr/share/povray-3.7/include" CACHE PATH
    "Folder of the standard POV-Ray include files")

if(SOLIDRAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# solidray_add_tests(NAME LIBRARY SOURCES...): one test binary per library.
function(solidray_add_tests name library)
  if(SOLIDRAY_BUILD_TESTS)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      SOLIDRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SOLIDRAY_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/geometry)
add_subdirectory(src/accel)
add_subdirectory(src/image)
add_subdirectory(src/scene)
add_subdirectory(src/render)
add_subdirectory(app)
add_subdirectory(tools)
if(SOLIDRAY_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# The fuzz target (SOLIDRAY_FUZZ) and the test replaying the inputs it found (always).
add_subdirectory(fuzz)
if(SOLIDRAY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
