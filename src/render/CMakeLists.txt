add_library(solidray_render
  film.cpp
  fog.cpp
  rainbow.cpp
  radiosity.cpp
  photon_map.cpp
  photon_shooting.cpp
  radiosity_pretrace.cpp
  media.cpp
  renderer.cpp
  sky.cpp
  dispersion.cpp
  aov.cpp
  subsurface_profile.cpp
  subsurface.cpp
  shading.cpp)
target_link_libraries(solidray_render PUBLIC solidray_scene solidray_image PRIVATE TBB::tbb)

solidray_add_tests(render_test solidray_render
  film_test.cpp
  alpha_test.cpp
  fog_test.cpp
  rainbow_test.cpp
  radiosity_test.cpp
  media_test.cpp
  highlight_power_test.cpp
  iridescence_test.cpp
  dispersion_test.cpp
  optics_test.cpp
  subsurface_profile_test.cpp
  subsurface_test.cpp
  photon_map_test.cpp
  media_photons_test.cpp
  shading_test.cpp
  renderer_test.cpp)
