#pragma once

#include "image/image.hpp"

namespace solidray {

// How two images of the same size differ, measured on a 0–255 scale per channel.
struct ImageDifference {
  double psnr_db = 0;           // 10·log10(255² / MSE) over all channels; +inf for identical images
  double visible_share = 0;     // share of pixels where some channel differs by more than the threshold
  int max_difference = 0;       // largest per-channel difference
  double mean_difference = 0;   // mean absolute per-channel difference
  // The largest difference, over the three channels, of the two images' mean colours: how far
  // apart they are overall, whatever their detail (for structural comparisons of noise).
  double mean_color_difference = 0;
  // The alpha channels (Image::alpha) compared on the same scale; an image without alpha
  // counts as opaque. +inf when both are the same (also when neither has alpha).
  double alpha_psnr_db = 0;
  int max_alpha_difference = 0;
};

// Compares two images of equal size (different sizes: throws std::invalid_argument).
// `visible_threshold` (0–255 scale) is the per-channel difference counted as visible.
ImageDifference compare_images(const Image& a, const Image& b, int visible_threshold = 8);

// The image averaged over a (2·radius + 1)² box around each pixel (the box clipped at the
// borders), at the same bit depth: detail finer than the box is removed, so two renders of
// noise patterns with the same character but not the same noise compare by their structure.
// radius 0 returns a copy.
Image box_blur(const Image& image, int radius);

}  // namespace solidray
