add_library(solidray_image
  image_writer.cpp
  png_io.cpp
  ppm_writer.cpp
  image_compare.cpp)
target_link_libraries(solidray_image PUBLIC solidray_core PRIVATE PNG::PNG)

solidray_add_tests(image_test solidray_image
  image_test.cpp
  image_compare_test.cpp)
