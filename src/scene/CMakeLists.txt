add_library(solidray_scene
  # scene description and construction
  material.cpp
  image_map.cpp
  material_map.cpp
  truetype.cpp
  color_map.cpp
  pattern.cpp
  warp.cpp
  cube_patterns.cpp
  block_patterns.cpp
  tiling.cpp
  density_file.cpp
  slope_pattern.cpp
  facets_normal.cpp
  fractal_pattern.cpp
  noise.cpp
  noise_patterns.cpp
  normal.cpp
  bump_map.cpp
  slope_map.cpp
  camera.cpp
  mesh_camera.cpp
  focal_blur.cpp
  spline.cpp
  builder.cpp
  # the scene language
  lexer.cpp
  value.cpp
  parser.cpp
  parser_arrays.cpp
  parser_construction.cpp
  parser_diagnostics.cpp
  parser_directives.cpp
  parser_expressions.cpp
  parser_fog.cpp
  parser_rainbow.cpp
  parser_radiosity.cpp
  parser_photons.cpp
  parser_media.cpp
  parser_functions.cpp
  parser_input.cpp
  parser_keywords.cpp
  parser_materials.cpp
  parser_pigments.cpp
  parser_warps.cpp
  parser_special_patterns.cpp
  parser_image_map.cpp
  parser_density_file.cpp
  parser_height_field.cpp
  parser_meshes.cpp
  parser_mesh_camera.cpp
  parser_nurbs.cpp
  parser_scene.cpp
  parser_shapes.cpp
  parser_splines.cpp
  parser_julia.cpp
  parser_text.cpp
  parser_texture_maps.cpp
  parser_user_functions.cpp
  parser_function_compiler.cpp
  internal_functions.cpp
  source_reader.cpp)
# tinyobjloader: its header only (parser_meshes.cpp compiles the implementation), so that the
# program does not load libtinyobjloader.so at every start; find_package still requires it.
target_link_libraries(solidray_scene PUBLIC solidray_accel solidray_geometry solidray_core PRIVATE solidray_image)
target_compile_definitions(solidray_scene PRIVATE
  SOLIDRAY_POVRAY_INCLUDE_DIR="${SOLIDRAY_POVRAY_INCLUDE_DIR}")

solidray_add_tests(scene_test solidray_scene
  camera_test.cpp
  mesh_camera_test.cpp
  focal_blur_test.cpp
  pattern_test.cpp
  pattern_parser_test.cpp
  warp_test.cpp
  cube_patterns_test.cpp
  block_patterns_test.cpp
  tiling_test.cpp
  density_file_test.cpp
  slope_pattern_test.cpp
  facets_normal_test.cpp
  fractal_pattern_test.cpp
  image_map_test.cpp
  bump_map_test.cpp
  normal_slope_test.cpp
  crackle_test.cpp
  material_map_test.cpp
  truetype_test.cpp
  text_parser_test.cpp
  builder_test.cpp
  lexer_test.cpp
  parser_test.cpp
  parser_language_test.cpp
  parser_input_test.cpp
  mesh_parser_test.cpp
  uv_mapping_test.cpp
  nurbs_parser_test.cpp
  parser_sky_and_lights_test.cpp
  parser_fog_test.cpp
  parser_rainbow_test.cpp
  parser_radiosity_test.cpp
  parser_photons_test.cpp
  parser_media_test.cpp
  texture_map_test.cpp
  normal_map_test.cpp
  copy_on_write_test.cpp
  spline_test.cpp
  function_compiler_test.cpp)
if(SOLIDRAY_BUILD_TESTS)
  target_link_libraries(scene_test PRIVATE solidray_image)  # image_map_test writes PNG files
endif()
if(SOLIDRAY_BUILD_TESTS)
  # truetype_test.cpp reads the fonts POV-Ray ships beside its include files.
  target_compile_definitions(scene_test PRIVATE SOLIDRAY_POVRAY_INCLUDE_DIR="${SOLIDRAY_POVRAY_INCLUDE_DIR}")
endif()
