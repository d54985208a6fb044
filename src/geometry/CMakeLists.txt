add_library(solidray_geometry
  shape.cpp
  sphere.cpp
  plane.cpp
  box.cpp
  disc.cpp
  cylinder.cpp
  cone.cpp
  quadric.cpp
  torus.cpp
  csg.cpp
  clipped.cpp)
target_link_libraries(solidray_geometry PUBLIC solidray_core)

solidray_add_tests(geometry_test solidray_geometry
  sphere_test.cpp
  plane_test.cpp
  box_test.cpp
  disc_test.cpp
  cylinder_test.cpp
  cone_test.cpp
  quadric_test.cpp
  torus_test.cpp
  csg_test.cpp
  clipped_test.cpp)
