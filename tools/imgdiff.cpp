// solidray-imgdiff: compares two PNG images and checks the difference against limits.
//
//   solidray-imgdiff A.png B.png [--threshold N] [--min-psnr DB] [--max-visible-share F]
//                    [--diff-image OUT.png] [--blur RADIUS] [--max-mean-difference D]
//                    [--min-alpha-psnr DB]
//
// --blur box-blurs both images (a (2R+1)² box) before comparing: renders of noise patterns made
// with a different noise than POV-Ray's compare by structure, not pixel for pixel.
// mean_color_difference is the largest per-channel difference of the two mean colours.
// alpha_psnr (dB) compares the alpha channels (an image without one counts as opaque); the
// colour measures compare the colour channels only.
//
// Prints one line, `psnr_db=… visible_share=… max_difference=… mean_difference=…`, on stdout.
// Exit status: 0 when every given limit is met, 1 when one is not (the reasons go to stderr),
// 2 on bad input (a file that cannot be read, images of different sizes, bad options).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "image/image.hpp"
#include "image/image_compare.hpp"

namespace {

constexpr int exit_limit_not_met = 1;
constexpr int exit_bad_input = 2;

// |A − B| per channel on the 0–255 scale, multiplied by `gain` so that small errors show.
solidray::Image difference_image(const solidray::Image& a, const solidray::Image& b, double gain) {
  solidray::Image out;
  out.width = a.width;
  out.height = a.height;
  out.bits = 8;
  out.samples.resize(a.samples.size());
  const double scale_a = 255.0 / a.max_value();
  const double scale_b = 255.0 / b.max_value();
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    const double d = std::abs(a.samples[i] * scale_a - b.samples[i] * scale_b) * gain;
    out.samples[i] = std::uint16_t(std::clamp(d + 0.5, 0.0, 255.0));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compares two PNG images: PSNR, share of visibly different pixels, largest and mean difference"};
  std::string path_a;
  std::string path_b;
  int threshold = 8;
  std::optional<double> min_psnr;
  std::optional<double> max_visible_share;
  std::string diff_image;
  double diff_gain = 4;
  int blur = 0;
  std::optional<double> max_mean_difference;
  std::optional<double> min_alpha_psnr;
  app.add_option("A", path_a, "First image (PNG)")->required();
  app.add_option("B", path_b, "Second image (PNG)")->required();
  app.add_option("--threshold", threshold,
                 "Per-channel difference (0-255 scale) above which a pixel counts as visibly different")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  app.add_option("--min-psnr", min_psnr, "Fail (exit 1) when the PSNR in dB is below this");
  app.add_option("--max-visible-share", max_visible_share,
                 "Fail (exit 1) when the share (0-1) of visibly different pixels is above this")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--diff-image", diff_image, "Write |A-B|, amplified by --diff-gain, to this PNG");
  app.add_option("--blur", blur, "Box-blur both images by this radius (pixels) before comparing")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--max-mean-difference", max_mean_difference,
                 "Fail (exit 1) when the mean colours differ by more than this (0-255) in some channel");
  app.add_option("--min-alpha-psnr", min_alpha_psnr,
                 "Fail (exit 1) when the PSNR of the alpha channels (no alpha: opaque) is below this");
  app.add_option("--diff-gain", diff_gain, "Amplification of the difference image")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }

  solidray::ImageDifference difference;
  try {
    const solidray::Image a = solidray::box_blur(solidray::read_png(path_a), blur);
    const solidray::Image b = solidray::box_blur(solidray::read_png(path_b), blur);
    difference = solidray::compare_images(a, b, threshold);
    if (!diff_image.empty()) {
      solidray::check_writable(diff_image);
      solidray::write_image(difference_image(a, b, diff_gain), diff_image, solidray::ImageFormat::png);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "solidray-imgdiff: {}\n", e.what());
    return exit_bad_input;
  }

  fmt::print(
      "psnr_db={:.2f} visible_share={:.6f} max_difference={} mean_difference={:.4f} mean_color_difference={:.3f} "
      "alpha_psnr={:.2f} max_alpha_difference={}\n",
      difference.psnr_db, difference.visible_share, difference.max_difference, difference.mean_difference,
      difference.mean_color_difference, difference.alpha_psnr_db, difference.max_alpha_difference);
  std::fflush(stdout);  // the measurements first, then any verdict on stderr

  bool met = true;
  if (min_psnr && !(difference.psnr_db >= *min_psnr)) {
    fmt::print(stderr, "solidray-imgdiff: PSNR {:.2f} dB is below the minimum {} dB\n", difference.psnr_db, *min_psnr);
    met = false;
  }
  if (max_visible_share && difference.visible_share > *max_visible_share) {
    fmt::print(stderr,
               "solidray-imgdiff: {:.6f} of the pixels differ visibly (threshold {}), more than the allowed {}\n",
               difference.visible_share, threshold, *max_visible_share);
    met = false;
  }
  if (max_mean_difference && difference.mean_color_difference > *max_mean_difference) {
    fmt::print(stderr, "solidray-imgdiff: the mean colours differ by {:.3f}, more than the allowed {}\n",
               difference.mean_color_difference, *max_mean_difference);
    met = false;
  }
  if (min_alpha_psnr && !(difference.alpha_psnr_db >= *min_alpha_psnr)) {
    fmt::print(stderr, "solidray-imgdiff: alpha PSNR {:.2f} dB is below the minimum {} dB\n", difference.alpha_psnr_db,
               *min_alpha_psnr);
    met = false;
  }
  return met ? 0 : exit_limit_not_met;
}
