# Google Benchmark micro-benchmarks: `build/bench/solidray-microbench`.
add_executable(solidray-microbench
  intersection_bench.cpp
  primitives_bench.cpp
  csg_bench.cpp
  render_bench.cpp
  noise_bench.cpp
  png_bench.cpp)
target_link_libraries(solidray-microbench PRIVATE solidray_render solidray_image benchmark::benchmark_main)

# The Embree floor: bare camera + shadow queries against the full render (docs/performance.md).
add_executable(solidray-embree-floor embree_floor.cpp)
target_link_libraries(solidray-embree-floor PRIVATE solidray_render TBB::tbb fmt::fmt)

if(SOLIDRAY_BUILD_TESTS)
  # Every micro-benchmark once, in a short mode: they keep compiling and running. No timing
  # is asserted (CI machines are shared and noisy); the figures live in docs/performance.md.
  add_test(NAME bench.microbenchmarks_run COMMAND solidray-microbench --benchmark_min_time=0.001)
  # The floor tool once on a small frame, and on a scene that is not there: a diagnostic
  # and status 1, not an uncaught exception (it aborted).
  add_test(NAME bench.embree_floor_run
           COMMAND solidray-embree-floor ${CMAKE_CURRENT_SOURCE_DIR}/scenes/golfball.pov -W 64 -H 48 --threads 1 --runs 1)
  set_tests_properties(bench.embree_floor_run PROPERTIES PASS_REGULAR_EXPRESSION "render/floor [0-9.]+")
  add_test(NAME bench.embree_floor_bad_scene
           COMMAND bash -c "\"$0\" no-such-scene.pov 2>&1; echo \"status $?\"" $<TARGET_FILE:solidray-embree-floor>)
  set_tests_properties(bench.embree_floor_bad_scene PROPERTIES
                       PASS_REGULAR_EXPRESSION "error: cannot open scene file 'no-such-scene.pov'.status 1")
endif()

# The mesh layer's share of the one-million-triangle target (bench/mesh-million runs it).
add_executable(solidray-mesh-build mesh_build.cpp)
target_link_libraries(solidray-mesh-build PRIVATE solidray_accel fmt::fmt)

# The PNG encoder's compression step on rendered frames: zlib levels 1 and 2 against the
# scanline deflater (sizes and best-of-N times; docs/performance.md).
add_executable(solidray-png-deflate png_deflate.cpp)
target_link_libraries(solidray-png-deflate PRIVATE solidray_image ZLIB::ZLIB fmt::fmt)
target_include_directories(solidray-png-deflate PRIVATE ${PROJECT_SOURCE_DIR}/src)
