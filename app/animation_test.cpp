#include "animation.hpp"

#include <gtest/gtest.h>

#include "command_line.hpp"

namespace solidray {
namespace {

// The expected values are POV-Ray 3.7's: its #debug output of the built-in values and the
// files it wrote, for the same switches.
TEST(Animation, AStillIsOneFrameAtClockZero) {
  const auto frames = animation_frames({});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(frames[0].animated);
  EXPECT_FALSE(frames[0].clock_on);
  EXPECT_EQ(frames[0].frame_number, 0);
  EXPECT_EQ(frames[0].clock_delta, 0);
  EXPECT_EQ(frame_output("out.png", frames[0], {}), "out.png");
  // +K0.5: a still at that clock, and clock_on is 1 (POV-Ray's).
  AnimationRequest k;
  k.clock = 0.5;
  const auto at = animation_frames(k);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(at[0].clock, 0.5);
  EXPECT_TRUE(at[0].clock_on);
  EXPECT_EQ(at[0].final_frame, 0);
}

TEST(Animation, FramesClocksAndFileNames) {
  AnimationRequest r;  // +KFI2 +KFF12 +KI1 +KF2 +SF10 +EF11
  r.initial_frame = 2;
  r.final_frame = 12;
  r.initial_clock = 1;
  r.final_clock = 2;
  r.subset_start = 10;
  r.subset_end = 11;
  const auto frames = animation_frames(r);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame_number, 10);
  EXPECT_DOUBLE_EQ(frames[0].clock, 1.8);
  EXPECT_DOUBLE_EQ(frames[1].clock, 1.9);
  EXPECT_DOUBLE_EQ(frames[0].clock_delta, 0.1);
  EXPECT_EQ(frames[0].initial_frame, 2);
  EXPECT_EQ(frames[0].final_frame, 12);
  EXPECT_TRUE(frames[0].clock_on);
  EXPECT_EQ(frame_output("dir/out.png", frames[0], r), "dir/out10.png");
  // +KFF3: frames 1…3 at clocks 0, 0.5, 1 in out1…out3; +KFF12: out01…; +KFF120: out009.
  AnimationRequest three;
  three.final_frame = 3;
  const auto f3 = animation_frames(three);
  ASSERT_EQ(f3.size(), 3u);
  EXPECT_EQ(f3[2].clock, 1.0);
  EXPECT_EQ(f3[1].clock_delta, 0.5);
  EXPECT_EQ(frame_output("out.png", f3[0], three), "out1.png");
  AnimationRequest twelve;
  twelve.final_frame = 12;
  EXPECT_EQ(frame_output("out.png", animation_frames(twelve)[0], twelve), "out01.png");
  twelve.final_frame = 120;
  EXPECT_EQ(frame_output("a.b.png", animation_frames(twelve)[8], twelve), "a.b009.png");
  // +KFI0 +KFF2: frame 0 is a frame too.
  AnimationRequest zero;
  zero.initial_frame = 0;
  zero.final_frame = 2;
  EXPECT_EQ(animation_frames(zero).front().frame_number, 0);
  EXPECT_EQ(frame_output("out.png", animation_frames(zero).front(), zero), "out0.png");
}

TEST(Animation, CyclicStopsOneStepShort) {
  AnimationRequest r;  // +KFF3 +KC: clocks 0, 1/3, 2/3 and final_frame reads 4
  r.final_frame = 3;
  r.cyclic = true;
  const auto frames = animation_frames(r);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_DOUBLE_EQ(frames[2].clock, 2.0 / 3);
  EXPECT_DOUBLE_EQ(frames[0].clock_delta, 1.0 / 3);
  EXPECT_EQ(frames[0].final_frame, 4);
  EXPECT_EQ(frame_output("out.png", frames[2], r), "out3.png");
}

TEST(Animation, BadRangesAreUsageErrors) {
  AnimationRequest r;
  r.initial_frame = 5;
  r.final_frame = 2;
  EXPECT_THROW(animation_frames(r), UsageError);
  r.final_frame = 8;
  r.subset_start = 9;
  EXPECT_THROW(animation_frames(r), UsageError);
  // One frame: clock is the initial clock (POV-Ray computes 0/0).
  AnimationRequest one;
  one.initial_frame = one.final_frame = 5;
  one.initial_clock = 0.25;
  const auto frames = animation_frames(one);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].clock, 0.25);
  EXPECT_EQ(frames[0].clock_delta, 0);
}

TEST(Animation, PovRaySwitches) {
  const CommandLine cl = parse_command_line({"s.pov", "+KFI2", "+kff12", "+KI1", "+KF2.5", "+KC", "+SF3", "+EF4"});
  EXPECT_EQ(cl.animation.initial_frame, 2);
  EXPECT_EQ(cl.animation.final_frame, 12);
  EXPECT_EQ(cl.animation.initial_clock, 1);
  EXPECT_EQ(cl.animation.final_clock, 2.5);
  EXPECT_TRUE(cl.animation.cyclic);
  EXPECT_EQ(cl.animation.subset_start, 3);
  EXPECT_EQ(cl.animation.subset_end, 4);
  EXPECT_EQ(parse_command_line({"+K0.75"}).animation.clock, 0.75);
  EXPECT_FALSE(parse_command_line({"-KC"}).animation.cyclic);
  EXPECT_EQ(parse_command_line({"--final-frame", "7", "--clock", "2"}).animation.final_frame, 7);
  EXPECT_THROW(parse_command_line({"--subset-start", "0.5"}), UsageError);
}

}  // namespace
}  // namespace solidray
