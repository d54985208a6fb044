add_library(solidray_image
  image_writer.cpp
  png_io.cpp
  png_stream.cpp
  zlib_bands.cpp
  ppm_writer.cpp
  exr_io.cpp
  image_compare.cpp)
target_link_libraries(solidray_image PUBLIC solidray_core PRIVATE PNG::PNG ZLIB::ZLIB TBB::tbb OpenEXR::OpenEXR)

solidray_add_tests(image_test solidray_image
  image_test.cpp
  image_compare_test.cpp
  zlib_bands_test.cpp
  png_stream_test.cpp)
