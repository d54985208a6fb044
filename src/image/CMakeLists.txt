add_library(solidray_image
  image_writer.cpp
  png_io.cpp
  png_stream.cpp
  zlib_bands.cpp
  fast_deflate.cpp
  deflate_huffman.cpp
  ppm_writer.cpp
  tga_writer.cpp
  bmp_writer.cpp
  hdr_writer.cpp
  pnm_reader.cpp
  tga_reader.cpp
  jpeg_io.cpp
  codec_module.cpp
  tiff_reader.cpp
  gif_reader.cpp
  hdr_reader.cpp
  image_file.cpp
  exr_io.cpp
  image_compare.cpp)
target_link_libraries(solidray_image PUBLIC solidray_core PRIVATE PNG::PNG ZLIB::ZLIB TBB::tbb ${CMAKE_DL_LIBS})

# OpenEXR lives in a module that exr_io.cpp loads with dlopen when an EXR file is first
# written or read, so that programs writing PNG do not load OpenEXR and its three libraries
# at start-up (docs/performance.md). The build path is compiled in; a copy beside the
# executable or $SOLIDRAY_EXR_MODULE is looked for first.
add_library(solidray_exr MODULE exr_codec.cpp)
target_link_libraries(solidray_exr PRIVATE OpenEXR::OpenEXR)
target_include_directories(solidray_exr PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(solidray_image solidray_exr)

# libjpeg (libjpeg-turbo) likewise, for JPEG images read by image_map and height_field.
add_library(solidray_jpeg MODULE jpeg_codec.cpp)
target_link_libraries(solidray_jpeg PRIVATE JPEG::JPEG)
target_include_directories(solidray_jpeg PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(solidray_image solidray_jpeg)

target_compile_definitions(solidray_image PRIVATE
  SOLIDRAY_EXR_MODULE_NAME="$<TARGET_FILE_NAME:solidray_exr>"
  SOLIDRAY_EXR_MODULE_PATH="$<TARGET_FILE:solidray_exr>"
  SOLIDRAY_JPEG_MODULE_NAME="$<TARGET_FILE_NAME:solidray_jpeg>"
  SOLIDRAY_JPEG_MODULE_PATH="$<TARGET_FILE:solidray_jpeg>")

solidray_add_tests(image_test solidray_image
  image_test.cpp
  image_file_test.cpp
  image_compare_test.cpp
  alpha_writers_test.cpp
  zlib_bands_test.cpp
  fast_deflate_test.cpp
  png_stream_test.cpp
  codec_module_test.cpp)
if(TARGET image_test)  # no tests in the fuzzer's build (SOLIDRAY_BUILD_TESTS=OFF)
  target_link_libraries(image_test PRIVATE JPEG::JPEG)  # image_file_test.cpp writes JPEGs
  target_compile_definitions(image_test PRIVATE SOLIDRAY_JPEG_MODULE_PATH="$<TARGET_FILE:solidray_jpeg>")
endif()
