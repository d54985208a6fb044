#include "animation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "command_line.hpp"

namespace solidray {

std::vector<FrameValues> animation_frames(const AnimationRequest& request) {
  if (!request.final_frame) {
    FrameValues still;
    if (request.clock) {
      still.clock = *request.clock;
      still.clock_on = true;
    }
    return {still};
  }
  const int first = request.initial_frame.value_or(1), last = *request.final_frame;
  if (last < first)
    throw UsageError{fmt::format("the final frame ({}) comes before the initial frame ({})", last, first)};
  const int from = std::max(first, request.subset_start.value_or(first));
  const int to = std::min(last, request.subset_end.value_or(last));
  if (from > to)
    throw UsageError{fmt::format("the subset of frames {}…{} holds no frame of the animation {}…{}",
                                 request.subset_start.value_or(first), request.subset_end.value_or(last), first, last)};
  const int steps = last - first + (request.cyclic ? 1 : 0);
  const double delta = steps > 0 ? (request.final_clock - request.initial_clock) / steps : 0.0;
  std::vector<FrameValues> frames;
  for (int f = from; f <= to; ++f) {
    FrameValues v;
    v.animated = true;
    v.clock_on = true;
    v.frame_number = f;
    v.initial_frame = first;
    v.final_frame = last + (request.cyclic ? 1 : 0);
    v.initial_clock = request.initial_clock;
    v.final_clock = request.final_clock;
    v.clock_delta = delta;
    v.clock = steps > 0 ? request.initial_clock + (request.final_clock - request.initial_clock) * (f - first) / steps
                        : request.initial_clock;
    frames.push_back(v);
  }
  return frames;
}

std::filesystem::path frame_output(const std::filesystem::path& output, const FrameValues& frame,
                                   const AnimationRequest& request) {
  if (!frame.animated) return output;
  const int digits = static_cast<int>(std::to_string(request.final_frame.value_or(frame.frame_number)).size());
  std::filesystem::path numbered = output;
  numbered.replace_filename(fmt::format("{}{:0{}d}{}", output.stem().string(), frame.frame_number, digits,
                                        output.extension().string()));
  return numbered;
}

}  // namespace solidray
