// The search for codec modules: a missing module names every place looked at, a library that
// is not the module is refused, and the real JPEG module is found through the environment.

#include "image/codec_module.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace solidray::detail {
namespace {

const char* const kJpegEntries[] = {"solidray_jpeg_read", nullptr};

TEST(CodecModule, MissingModuleNamesEveryCandidate) {
  ::setenv("SOLIDRAY_TEST_MODULE", "/nonexistent/env/libx.so", 1);
  void* found[1] = {};
  try {
    open_codec_module({"SOLIDRAY_TEST_MODULE", "libsolidray_nothing.so", "/nonexistent/build/libx.so", "Test"},
                      kJpegEntries, found);
    FAIL() << "no module exists, yet one was loaded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the Test module libsolidray_nothing.so could not be loaded"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/env/libx.so"), std::string::npos) << what;
    EXPECT_NE(what.find("libsolidray_nothing.so:"), std::string::npos) << what;  // beside the executable
    EXPECT_NE(what.find("/nonexistent/build/libx.so"), std::string::npos) << what;
  }
  EXPECT_EQ(found[0], nullptr);
  ::unsetenv("SOLIDRAY_TEST_MODULE");
}

TEST(CodecModule, LibraryWithoutTheEntryPointsIsRefused) {
  // The JPEG module exists but does not export the OpenEXR module's entry points.
  const char* const exr_entries[] = {"solidray_exr_encode", "solidray_exr_read", nullptr};
  void* found[2] = {};
  try {
    open_codec_module({"SOLIDRAY_TEST_MODULE_UNSET", "libsolidray_nothing.so", SOLIDRAY_JPEG_MODULE_PATH, "OpenEXR"},
                      exr_entries, found);
    FAIL() << "the JPEG module was taken for the OpenEXR one";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not the solidray OpenEXR module"), std::string::npos) << e.what();
  }
  EXPECT_EQ(found[0], nullptr);
  EXPECT_EQ(found[1], nullptr);
}

TEST(CodecModule, EnvironmentVariableComesFirst) {
  ::setenv("SOLIDRAY_TEST_MODULE", SOLIDRAY_JPEG_MODULE_PATH, 1);
  void* found[1] = {};
  open_codec_module({"SOLIDRAY_TEST_MODULE", "libsolidray_nothing.so", "/nonexistent/build/libx.so", "JPEG"},
                    kJpegEntries, found);
  EXPECT_NE(found[0], nullptr);
  ::unsetenv("SOLIDRAY_TEST_MODULE");
}

}  // namespace
}  // namespace solidray::detail
