#include "command_line.hpp"

#include <gtest/gtest.h>

namespace solidray {
namespace {

TEST(CommandLine, Defaults) {
  const CommandLine cl = parse_command_line({});
  EXPECT_FALSE(cl.scene);
  EXPECT_FALSE(cl.output);
  EXPECT_EQ(cl.width, 800);
  EXPECT_EQ(cl.height, 600);
  EXPECT_EQ(cl.threads, 0);
  EXPECT_FALSE(cl.quiet);
}

TEST(CommandLine, OwnOptions) {
  const CommandLine cl =
      parse_command_line({"scene.pov", "-o", "out.png", "-W", "320", "-H", "240", "--threads", "2", "-L", "a", "-L", "b", "-q"});
  EXPECT_EQ(cl.scene->string(), "scene.pov");
  EXPECT_EQ(cl.output->string(), "out.png");
  EXPECT_EQ(cl.width, 320);
  EXPECT_EQ(cl.height, 240);
  EXPECT_EQ(cl.threads, 2);
  ASSERT_EQ(cl.library_paths.size(), 2u);
  EXPECT_EQ(cl.library_paths[1].string(), "b");
  EXPECT_TRUE(cl.quiet);
}

TEST(CommandLine, AlphaOutput) {
  EXPECT_FALSE(parse_command_line({}).alpha);
  EXPECT_TRUE(parse_command_line({"--alpha"}).alpha);
  EXPECT_TRUE(parse_command_line({"+UA"}).alpha);
  EXPECT_TRUE(parse_command_line({"+ua"}).alpha);
  // The later switch wins, as in POV-Ray.
  EXPECT_FALSE(parse_command_line({"+UA", "-UA"}).alpha);
  EXPECT_TRUE(parse_command_line({"-UA", "+UA"}).alpha);
  EXPECT_TRUE(parse_command_line({"+UA"}).warnings.empty());
  EXPECT_NE(help_text().find("--alpha"), std::string::npos);
  EXPECT_NE(help_text().find("+UA"), std::string::npos);
}

TEST(CommandLine, GreyOutput) {
  EXPECT_FALSE(parse_command_line({}).grayscale);
  EXPECT_TRUE(parse_command_line({"--grayscale"}).grayscale);
  const CommandLine png = parse_command_line({"+FNg"});
  EXPECT_TRUE(png.grayscale);
  EXPECT_EQ(png.format, "png");
  const CommandLine pgm = parse_command_line({"+fpG"});
  EXPECT_TRUE(pgm.grayscale);
  EXPECT_EQ(pgm.format, "ppm");
  EXPECT_FALSE(parse_command_line({"+FN16"}).grayscale);
  // POV-Ray 3.7 refuses a bit count after the g, and grey TGA, BMP or JPEG files.
  EXPECT_THROW(parse_command_line({"+FNg16"}), UsageError);
  EXPECT_THROW(parse_command_line({"+FTg"}), UsageError);
  EXPECT_NE(help_text().find("--grayscale"), std::string::npos);
}

TEST(CommandLine, PovRaySpellings) {
  const CommandLine cl = parse_command_line({"+W320", "+h240", "+Oout.png", "+L/usr/share/x", "+WT1", "-D", "-A", "+Iscene.pov"});
  EXPECT_EQ(cl.width, 320);
  EXPECT_EQ(cl.height, 240);
  EXPECT_EQ(cl.output->string(), "out.png");
  EXPECT_EQ(cl.library_paths.at(0).string(), "/usr/share/x");
  EXPECT_EQ(cl.threads, 1);
  EXPECT_EQ(cl.scene->string(), "scene.pov");
  EXPECT_TRUE(cl.warnings.empty());
}

TEST(CommandLine, AttachedShortValues) {
  const CommandLine cl = parse_command_line({"-W320", "-H240"});
  EXPECT_EQ(cl.width, 320);
  EXPECT_EQ(cl.height, 240);
}

TEST(CommandLine, AntialiasingSwitches) {
  CommandLine cl = parse_command_line({"+A0.2", "+R4", "-J"});
  EXPECT_TRUE(cl.warnings.empty());
  EXPECT_EQ(cl.antialias_threshold, 0.2);
  EXPECT_EQ(cl.antialias_depth, 4);
  EXPECT_EQ(cl.jitter, 0.0);
  cl = parse_command_line({"+A", "+J0.5"});
  EXPECT_EQ(cl.antialias_threshold, 0.3);  // POV-Ray's default threshold
  EXPECT_EQ(cl.jitter, 0.5);
  cl = parse_command_line({"+A0.2", "-A"});  // the later switch wins, as in POV-Ray
  EXPECT_FALSE(cl.antialias_threshold);
  cl = parse_command_line({"-A", "--samples", "3"});
  EXPECT_FALSE(cl.antialias_threshold);
  EXPECT_EQ(cl.samples, 3);
  cl = parse_command_line({"+A0.3", "+AM2"});
  ASSERT_EQ(cl.warnings.size(), 1u);  // adaptive method 2 falls back to method 1
  EXPECT_NE(cl.warnings[0].find("method 1"), std::string::npos);
  EXPECT_THROW(parse_command_line({"+R0"}), UsageError);
}

TEST(CommandLine, UsageErrors) {
  EXPECT_THROW(parse_command_line({"-W", "0"}), UsageError);
  EXPECT_THROW(parse_command_line({"+W0"}), UsageError);
  EXPECT_THROW(parse_command_line({"-W", "abc"}), UsageError);
  EXPECT_THROW(parse_command_line({"--threads", "0"}), UsageError);
  EXPECT_THROW(parse_command_line({"--no-such-option"}), UsageError);
  EXPECT_THROW(parse_command_line({"a.pov", "b.pov"}), UsageError);
  EXPECT_THROW(parse_command_line({"+Zfoo"}), UsageError);
}

// POV-Ray's Declare=NAME=VALUE (any case) and --declare: float identifiers for the scene.
TEST(CommandLine, DeclaredIdentifiers) {
  const CommandLine cl = parse_command_line({"s.pov", "Declare=Fp=2.5", "--declare", "_n2=-3e2", "declare=Fp=1"});
  ASSERT_EQ(cl.declared.size(), 3u);
  EXPECT_EQ(cl.declared[0], (std::pair<std::string, double>{"Fp", 2.5}));
  EXPECT_EQ(cl.declared[1], (std::pair<std::string, double>{"_n2", -300.0}));
  EXPECT_EQ(cl.declared[2].second, 1.0);  // given again: the later one is declared last
  for (const char* bad : {"--declare=1x=3", "--declare=x", "--declare=x=", "--declare=x=2y", "--declare=x=nan"})
    EXPECT_THROW(parse_command_line({"s.pov", bad}), UsageError) << bad;
}

TEST(CommandLine, HelpMentionsExitStatuses) {
  EXPECT_TRUE(parse_command_line({"--help"}).help);
  EXPECT_TRUE(parse_command_line({"--version"}).version);
  EXPECT_NE(help_text().find("64"), std::string::npos);
}

TEST(CommandLine, OutputFormatsBitDepthAndAovs) {
  CommandLine cl = parse_command_line({"s.pov", "--format", "exr", "--aov", "albedo,depth"});
  EXPECT_EQ(cl.format, "exr");
  EXPECT_EQ(cl.bit_depth, 8);
  EXPECT_TRUE(cl.aov_albedo);
  EXPECT_FALSE(cl.aov_normal);
  EXPECT_TRUE(cl.aov_depth);
  cl = parse_command_line({"s.pov", "+FN16", "--aov", "normal"});
  EXPECT_EQ(cl.format, "png");
  EXPECT_EQ(cl.bit_depth, 16);
  EXPECT_TRUE(cl.aov_normal);
  cl = parse_command_line({"s.pov", "+fp", "--bit-depth", "16"});
  EXPECT_EQ(cl.format, "ppm");
  EXPECT_EQ(cl.bit_depth, 16);
  EXPECT_EQ(parse_command_line({"+FE"}).format, "exr");
  EXPECT_EQ(parse_command_line({"--file-gamma", "2.2"}).file_gamma, 2.2);
  EXPECT_EQ(parse_command_line({"--file-gamma", "sRGB"}).file_gamma, 0.0);
  EXPECT_EQ(parse_command_line({"File_Gamma=1.8"}).file_gamma, 1.8);
  EXPECT_EQ(parse_command_line({"Display_Gamma=2.2"}).warnings.size(), 1u);
  EXPECT_THROW(parse_command_line({"--file-gamma", "0"}), UsageError);
  EXPECT_THROW(parse_command_line({"--file-gamma", "2.2x"}), UsageError);
  EXPECT_THROW(parse_command_line({"--bit-depth", "12"}), UsageError);
  EXPECT_THROW(parse_command_line({"+FN12"}), UsageError);
  // POV-Ray's other output letters: TGA, run-length TGA, BMP, JPEG, Radiance HDR.
  EXPECT_EQ(parse_command_line({"+FT"}).format, "tga");
  EXPECT_EQ(parse_command_line({"+fc"}).format, "tga-rle");
  EXPECT_EQ(parse_command_line({"+FB"}).format, "bmp");
  EXPECT_EQ(parse_command_line({"+FJ"}).format, "jpeg");
  EXPECT_EQ(parse_command_line({"+FH"}).format, "hdr");
  EXPECT_EQ(parse_command_line({"--jpeg-quality", "40"}).jpeg_quality, 40);
  EXPECT_EQ(parse_command_line({}).jpeg_quality, 85);
  EXPECT_THROW(parse_command_line({"--jpeg-quality", "1"}), UsageError);
  EXPECT_THROW(parse_command_line({"--jpeg-quality", "101"}), UsageError);
  EXPECT_THROW(parse_command_line({"+FX"}), UsageError);
  EXPECT_THROW(parse_command_line({"--format", "tiff"}), UsageError);
  EXPECT_THROW(parse_command_line({"--aov", "albedo,colour"}), UsageError);
}

}  // namespace
}  // namespace solidray
