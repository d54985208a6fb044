#include "image/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace solidray {

// Both images are brought to one 0–255 scale (a 16-bit sample s counts as s·255/65535), so an
// 8-bit reference can be compared with a 16-bit render; for two 8-bit images every difference
// is an exact integer.
ImageDifference compare_images(const Image& a, const Image& b, int visible_threshold) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
  const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
  if (a.samples.size() < pixels * 3 || b.samples.size() < pixels * 3)
    throw std::invalid_argument("image has fewer samples than its size needs");

  const double scale_a = 255.0 / a.max_value();
  const double scale_b = 255.0 / b.max_value();
  double sum_squares = 0;
  double sum_absolute = 0;
  double largest = 0;
  std::size_t visible_pixels = 0;
  double channel_sum_a[3] = {0, 0, 0}, channel_sum_b[3] = {0, 0, 0};
  for (std::size_t p = 0; p < pixels; ++p) {
    bool visible = false;
    for (std::size_t c = 0; c < 3; ++c) {
      const double va = a.samples[p * 3 + c] * scale_a, vb = b.samples[p * 3 + c] * scale_b;
      channel_sum_a[c] += va;
      channel_sum_b[c] += vb;
      const double difference = std::abs(va - vb);
      sum_squares += difference * difference;
      sum_absolute += difference;
      if (difference > largest) largest = difference;
      if (difference > visible_threshold) visible = true;
    }
    if (visible) ++visible_pixels;
  }

  ImageDifference result;
  if (pixels == 0) {
    result.psnr_db = result.alpha_psnr_db = std::numeric_limits<double>::infinity();
    return result;
  }
  const double channel_count = double(pixels) * 3;
  const double mse = sum_squares / channel_count;
  result.psnr_db = mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / mse);
  result.visible_share = double(visible_pixels) / double(pixels);
  result.max_difference = int(std::lround(largest));
  result.mean_difference = sum_absolute / channel_count;
  for (std::size_t c = 0; c < 3; ++c)
    result.mean_color_difference =
        std::max(result.mean_color_difference, std::abs(channel_sum_a[c] - channel_sum_b[c]) / double(pixels));

  auto alpha_of = [&](const Image& image, double scale, std::size_t p) {
    return image.has_alpha() && p < image.alpha.size() ? image.alpha[p] * scale : 255.0;
  };
  double alpha_squares = 0, alpha_largest = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const double difference = std::abs(alpha_of(a, scale_a, p) - alpha_of(b, scale_b, p));
    alpha_squares += difference * difference;
    alpha_largest = std::max(alpha_largest, difference);
  }
  const double alpha_mse = alpha_squares / double(pixels);
  result.alpha_psnr_db =
      alpha_mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / alpha_mse);
  result.max_alpha_difference = int(std::lround(alpha_largest));
  return result;
}

Image box_blur(const Image& image, int radius) {
  if (radius <= 0) return image;
  const int w = image.width, h = image.height;
  Image out = image;
  // Separable: a running box sum along rows, then along columns, in doubles.
  std::vector<double> rows(std::size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int x0 = std::max(0, x - radius), x1 = std::min(w - 1, x + radius);
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int i = x0; i <= x1; ++i) sum += image.at(i, y, c);
        rows[(std::size_t(y) * w + x) * 3 + c] = sum / (x1 - x0 + 1);
      }
    }
  for (int y = 0; y < h; ++y) {
    const int y0 = std::max(0, y - radius), y1 = std::min(h - 1, y + radius);
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int j = y0; j <= y1; ++j) sum += rows[(std::size_t(j) * w + x) * 3 + c];
        out.samples[(std::size_t(y) * w + x) * 3 + c] = std::uint16_t(std::lround(sum / (y1 - y0 + 1)));
      }
  }
  return out;
}

}  // namespace solidray
