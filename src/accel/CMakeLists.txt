add_library(solidray_accel
  embree_scene.cpp)
target_link_libraries(solidray_accel PUBLIC solidray_geometry PRIVATE embree)

solidray_add_tests(accel_test solidray_accel
  embree_scene_test.cpp)
