add_library(solidray_geometry
  shape.cpp
  sphere.cpp
  plane.cpp)
target_link_libraries(solidray_geometry PUBLIC solidray_core)

solidray_add_tests(geometry_test solidray_geometry
  sphere_test.cpp
  plane_test.cpp)
