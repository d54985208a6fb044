#include "ini_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "command_line.hpp"

namespace solidray {
namespace {

std::filesystem::path write_ini(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "solidray_ini_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// A portfolio INI of POV-Ray's examples, with a section that must not be read.
TEST(IniFile, OptionsBecomeTheCommandLine) {
  const auto ini = write_ini("stars.ini",
                             "; Persistence Of Vision raytracer version 3.5 ini file.\n"
                             "Antialias=On\nAntialias_Threshold=0.2 ; a comment\nAntialias_Depth=2\n"
                             "+w200\n+h150\nOutput_File_Type=N\n"
                             "Input_File_Name=t_stars.pov\nOutput_File_Name=t_stars\n"
                             "Initial_Frame=1\nFinal_Frame=6\nCyclic_Animation=off\nDisplay=On\nVerbose=Off\n"
                             "Frobnicate=3\n"
                             "[Other]\nWidth=999\n");
  const CommandLine cl = parse_command_line({ini.string()});
  EXPECT_EQ(cl.scene->string(), (ini.parent_path() / "t_stars.pov").string());
  EXPECT_EQ(cl.output->string(), (ini.parent_path() / "t_stars.png").string());
  EXPECT_EQ(cl.width, 200);
  EXPECT_EQ(cl.height, 150);
  ASSERT_TRUE(cl.antialias_threshold);
  EXPECT_DOUBLE_EQ(*cl.antialias_threshold, 0.2);
  EXPECT_EQ(cl.antialias_depth, 2);
  EXPECT_EQ(cl.animation.initial_frame, 1);
  EXPECT_EQ(cl.animation.final_frame, 6);
  EXPECT_FALSE(cl.animation.cyclic);
  ASSERT_EQ(cl.warnings.size(), 1u);
  EXPECT_NE(cl.warnings[0].find("'Frobnicate' is not supported"), std::string::npos) << cl.warnings[0];
  // Later arguments override the INI's; the INI's threshold alone does not turn antialiasing on.
  const CommandLine later = parse_command_line({ini.string(), "-W", "64", "+KFF2"});
  EXPECT_EQ(later.width, 64);
  EXPECT_EQ(later.animation.final_frame, 2);
  // -A after the INI turns its antialiasing off, as in POV-Ray (tools/survey-examples renders
  // the examples' animation INIs so; each of their edges differed from POV-Ray's).
  EXPECT_FALSE(parse_command_line({ini.string(), "-A"}).antialias_threshold);
  EXPECT_TRUE(parse_command_line({"-A", ini.string()}).antialias_threshold);  // the INI is later
  const auto quiet = write_ini("quiet.ini", "Antialias_Threshold=0.1\nOutput_File_Type=E\nOutput_File_Name=out\n"
                                            "Clock=0.5\nLibrary_Path=inc\n");
  const CommandLine q = parse_command_line({"scene.pov", quiet.string()});
  EXPECT_FALSE(q.antialias_threshold);
  EXPECT_EQ(q.format, "exr");
  EXPECT_EQ(q.output->filename(), "out.exr");
  EXPECT_EQ(q.animation.clock, 0.5);
  ASSERT_EQ(q.library_paths.size(), 1u);
  EXPECT_EQ(q.library_paths[0], quiet.parent_path() / "inc");
}

// Output_File_Type's other letters give their extensions, and Compression (JPEG quality) is
// read as POV-Ray reads it: 0 and 1 are its default 85, values clip to 0…100.
TEST(IniFile, OutputTypesAndJpegCompression) {
  const auto tga = write_ini("tga.ini", "Output_File_Type=C\nOutput_File_Name=out\n");
  const CommandLine t = parse_command_line({"scene.pov", tga.string()});
  EXPECT_EQ(t.format, "tga-rle");
  EXPECT_EQ(t.output->filename(), "out.tga");
  const auto jpeg = write_ini("jpeg.ini", "Output_File_Type=J\nOutput_File_Name=out\nCompression=60\n");
  const CommandLine j = parse_command_line({"scene.pov", jpeg.string()});
  EXPECT_EQ(j.format, "jpeg");
  EXPECT_EQ(j.output->filename(), "out.jpg");
  EXPECT_EQ(j.jpeg_quality, 60);
  for (const auto& [value, quality] : std::vector<std::pair<std::string, int>>{{"0", 85}, {"1", 85}, {"-5", 85}, {"2", 2}, {"250", 100}}) {
    const auto ini = write_ini("q.ini", "Compression=" + value + "\n");
    EXPECT_EQ(parse_command_line({"scene.pov", ini.string()}).jpeg_quality, quality) << value;
  }
  const auto bad = write_ini("bad.ini", "Compression=high\n");
  EXPECT_THROW(parse_command_line({"scene.pov", bad.string()}), UsageError);
}

// A line of switches may hold a Key=Value too, as splinefollow.ini's
// `+kf0.1666 +kff20 +kc declare=fp=0` does: each word is taken on its own.
TEST(IniFile, OutputAlpha) {
  EXPECT_TRUE(parse_command_line({write_ini("alpha_on.ini", "Output_Alpha=On\n").string()}).alpha);
  EXPECT_TRUE(parse_command_line({write_ini("alpha_true.ini", "output_alpha = true\n").string()}).alpha);
  EXPECT_FALSE(parse_command_line({write_ini("alpha_off.ini", "Output_Alpha=off\n").string()}).alpha);
  // The command line after the INI file wins, either way.
  EXPECT_FALSE(parse_command_line({write_ini("alpha_on2.ini", "Output_Alpha=on\n").string(), "-UA"}).alpha);
  EXPECT_TRUE(parse_command_line({write_ini("alpha_off2.ini", "Output_Alpha=off\n").string(), "+UA"}).alpha);
  EXPECT_TRUE(parse_command_line({write_ini("alpha_on3.ini", "Output_Alpha=on\n").string()}).warnings.empty());
  EXPECT_THROW(parse_command_line({write_ini("alpha_bad.ini", "Output_Alpha=maybe\n").string()}), UsageError);
}

TEST(IniFile, GrayscaleOutput) {
  EXPECT_TRUE(parse_command_line({write_ini("grey_on.ini", "Grayscale_Output=true\n").string()}).grayscale);
  EXPECT_FALSE(parse_command_line({write_ini("grey_off.ini", "Grayscale_Output=off\n").string()}).grayscale);
  // Off after +FNg writes colour again (POV-Ray's later setting wins); the command line after
  // the INI file wins too.
  EXPECT_FALSE(parse_command_line({"+FNg", write_ini("grey_off2.ini", "Grayscale_Output=off\n").string()}).grayscale);
  EXPECT_TRUE(parse_command_line({write_ini("grey_off3.ini", "Grayscale_Output=off\n").string(), "+FNg"}).grayscale);
  EXPECT_THROW(parse_command_line({write_ini("grey_bad.ini", "Grayscale_Output=grey\n").string()}), UsageError);
}

TEST(IniFile, SwitchLinesMayHoldKeyValues) {
  const auto ini = write_ini("switches.ini", "Input_File_Name=s.pov\n+kf0.1666 +kff20 +kc declare=fp=0 Width=64\n");
  const CommandLine cl = parse_command_line({ini.string()});
  EXPECT_EQ(cl.animation.final_frame, 20);
  EXPECT_TRUE(cl.animation.cyclic);
  EXPECT_DOUBLE_EQ(cl.animation.final_clock, 0.1666);
  EXPECT_EQ(cl.width, 64);
  EXPECT_TRUE(cl.warnings.empty());
  ASSERT_EQ(cl.declared.size(), 1u);
  EXPECT_EQ(cl.declared[0].first, "fp");
  EXPECT_EQ(cl.declared[0].second, 0.0);
}

TEST(IniFile, ErrorsAreUsageErrors) {
  EXPECT_THROW(parse_command_line({"/no/such/folder/x.ini"}), UsageError);
  EXPECT_THROW(parse_command_line({write_ini("bad.ini", "Cyclic_Animation=maybe\n").string()}), UsageError);
  EXPECT_TRUE(is_ini_argument("a.INI"));
  EXPECT_FALSE(is_ini_argument("a.pov"));
  EXPECT_FALSE(is_ini_argument("+Ia.ini"));
}

}  // namespace
}  // namespace solidray
