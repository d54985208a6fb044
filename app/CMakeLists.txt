add_library(solidray_cli command_line.cpp animation.cpp ini_file.cpp)
target_link_libraries(solidray_cli PUBLIC solidray_core PRIVATE CLI11::CLI11 fmt::fmt)
target_include_directories(solidray_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(solidray main.cpp progress.cpp)
target_link_libraries(solidray PRIVATE solidray_cli solidray_render TBB::tbb)
target_compile_definitions(solidray PRIVATE
  SOLIDRAY_VERSION="${PROJECT_VERSION}"
  SOLIDRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

solidray_add_tests(cli_test solidray_cli command_line_test.cpp animation_test.cpp ini_file_test.cpp)

if(SOLIDRAY_BUILD_TESTS)
  add_test(NAME app.startup_libraries
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries_test.sh $<TARGET_FILE:solidray>)
endif()
