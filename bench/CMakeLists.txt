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
endif()

# The mesh layer's share of the one-million-triangle target (bench/mesh-million runs it).
add_executable(solidray-mesh-build mesh_build.cpp)
target_link_libraries(solidray-mesh-build PRIVATE solidray_accel fmt::fmt)

# The PNG encoder's compression step on rendered frames: zlib levels 1 and 2 against the
# scanline deflater (sizes and best-of-N times; docs/performance.md).
add_executable(solidray-png-deflate png_deflate.cpp)
target_link_libraries(solidray-png-deflate PRIVATE solidray_image ZLIB::ZLIB fmt::fmt)
target_include_directories(solidray-png-deflate PRIVATE ${PROJECT_SOURCE_DIR}/src)
