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
  poly.cpp
  triangle.cpp
  bicubic_patch.cpp
  nurbs_patch.cpp
  csg.cpp
  operand_bvh.cpp
  clipped.cpp
  mesh.cpp)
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
  poly_test.cpp
  triangle_test.cpp
  bicubic_patch_test.cpp
  nurbs_patch_test.cpp
  csg_test.cpp
  operand_bvh_test.cpp
  clipped_test.cpp
  mesh_test.cpp)
