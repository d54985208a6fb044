#pragma once
// POV-Ray's animation loop: the frames a command line asks for, the clock of each, and the
// file each frame is written to. Semantics checked against POV-Ray 3.7 (its #debug output of
// the built-in values and the files it writes):
//
//   +KFI<n> +KFF<m>  frames n…m (initial frame 1 by default); animation is on once +KFF is
//                    given. clock runs from +KI (default 0) to +KF (default 1):
//                    clock = KI + (KF − KI)·(frame − n)/(m − n), clock_delta the step.
//   +KC              cyclic: the step is (KF − KI)/(m − n + 1), so the last frame stops one
//                    step short of KF, and final_frame reads m + 1 (as POV-Ray's does).
//   +SF<a> +EF<b>    render only frames a…b of n…m; the clock is the full animation's.
//   +K<f>            a still at clock f (clock_on is then 1, as in POV-Ray).
//
// Without any of these: one still, clock 0, frame_number 0, every value 0. A frame's file is
// the output name with the frame number before the extension, zero-padded to the digits of
// the final frame (out.png → out01.png … out12.png). One deviation: an animation of a
// single frame (n = m) has clock KI and clock_delta 0 where POV-Ray gives NaN and ∞.

#include <filesystem>
#include <optional>
#include <vector>

namespace solidray {

struct AnimationRequest {
  std::optional<double> clock;  // +K: a still at this clock
  std::optional<int> initial_frame, final_frame;
  double initial_clock = 0.0, final_clock = 1.0;
  bool cyclic = false;
  std::optional<int> subset_start, subset_end;
};

// The built-in values one frame's parse sees, and where it is written.
struct FrameValues {
  int frame_number = 0, initial_frame = 0, final_frame = 0;
  double clock = 0.0, clock_delta = 0.0, initial_clock = 0.0, final_clock = 0.0;
  bool clock_on = false;
  bool animated = false;  // part of an animation: written to a numbered file
};

// The frames to render, in order (one for a still). Throws UsageError for a final frame
// before the initial one, or a subset outside the animation.
std::vector<FrameValues> animation_frames(const AnimationRequest& request);

// The file a frame is written to: `output` itself for a still, else the frame number before
// its extension, padded to the digits of the last frame of the animation.
std::filesystem::path frame_output(const std::filesystem::path& output, const FrameValues& frame,
                                   const AnimationRequest& request);

}  // namespace solidray
