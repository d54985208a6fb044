add_library(solidray_core
  error.cpp
  function_program.cpp
  roots.cpp
  span_algebra.cpp
  polynomial_roots.cpp
  transform.cpp)
target_include_directories(solidray_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(solidray_core PUBLIC fmt::fmt)

solidray_add_tests(core_test solidray_core
  vec3_test.cpp
  transform_test.cpp
  roots_test.cpp
  span_algebra_test.cpp
  polynomial_roots_test.cpp
  error_test.cpp
  huge_pages_test.cpp
  float_rounding_test.cpp
  small_sort_test.cpp)
