#include "render/dispersion.hpp"

#include <algorithm>
#include <array>

namespace solidray {
namespace {

// The spectrum's colour per 5 nm from 380 to 730 nm, in units of 10⁻⁴: POV-Ray 3.7's
// dispersed samples measured one by one (dispersion_samples 140 through a prism, 16-bit
// linear renders of a white stripe of brightness 40). Each pair of 2.5 nm samples came out
// equal and a whole number of these units, and POV-Ray's samples for 2, 3 and 7 bands are
// exactly these steps summed over the band, a step the band covers in part counted in
// proportion. The channels sum to <0.9938, 1, 0.9962>, not quite white, as in POV-Ray.
constexpr int spectrum_steps = 70;
constexpr std::array<std::array<int, 3>, spectrum_steps> spectrum_colour = {{
    {20, 0, 75},    // 380–385 nm
    {29, 0, 109},   // 385–390 nm
    {36, 0, 141},   // 390–395 nm
    {41, 0, 171},   // 395–400 nm
    {43, 0, 200},   // 400–405 nm
    {45, 0, 226},   // 405–410 nm
    {44, 0, 250},   // 410–415 nm
    {41, 0, 272},   // 415–420 nm
    {36, 0, 293},   // 420–425 nm
    {30, 0, 310},   // 425–430 nm
    {20, 0, 327},   // 430–435 nm
    {10, 0, 341},   // 435–440 nm
    {0, 0, 353},    // 440–445 nm
    {0, 0, 364},    // 445–450 nm
    {0, 0, 371},    // 450–455 nm
    {0, 0, 378},    // 455–460 nm
    {0, 0, 381},    // 460–465 nm
    {0, 0, 384},    // 465–470 nm
    {0, 0, 384},    // 470–475 nm
    {0, 0, 382},    // 475–480 nm
    {0, 0, 378},    // 480–485 nm
    {0, 0, 372},    // 485–490 nm
    {0, 0, 364},    // 490–495 nm
    {0, 45, 354},   // 495–500 nm
    {0, 86, 342},   // 500–505 nm
    {0, 125, 328},  // 505–510 nm
    {0, 161, 312},  // 510–515 nm
    {0, 195, 294},  // 515–520 nm
    {0, 227, 274},  // 520–525 nm
    {0, 256, 252},  // 525–530 nm
    {0, 283, 228},  // 530–535 nm
    {0, 306, 201},  // 535–540 nm
    {0, 329, 174},  // 540–545 nm
    {0, 347, 144},  // 545–550 nm
    {0, 364, 111},  // 550–555 nm
    {0, 378, 78},   // 555–560 nm
    {0, 390, 41},   // 560–565 nm
    {0, 399, 3},    // 565–570 nm
    {25, 406, 0},   // 570–575 nm
    {73, 410, 0},   // 575–580 nm
    {118, 412, 0},  // 580–585 nm
    {160, 411, 0},  // 585–590 nm
    {199, 407, 0},  // 590–595 nm
    {236, 403, 0},  // 595–600 nm
    {268, 393, 0},  // 600–605 nm
    {298, 384, 0},  // 605–610 nm
    {324, 370, 0},  // 610–615 nm
    {349, 354, 0},  // 615–620 nm
    {369, 337, 0},  // 620–625 nm
    {387, 316, 0},  // 625–630 nm
    {401, 292, 0},  // 630–635 nm
    {413, 268, 0},  // 635–640 nm
    {422, 239, 0},  // 640–645 nm
    {427, 208, 0},  // 645–650 nm
    {429, 176, 0},  // 650–655 nm
    {429, 140, 0},  // 655–660 nm
    {424, 102, 0},  // 660–665 nm
    {418, 62, 0},   // 665–670 nm
    {409, 19, 0},   // 670–675 nm
    {395, 0, 0},    // 675–680 nm
    {379, 0, 0},    // 680–685 nm
    {360, 0, 0},    // 685–690 nm
    {338, 0, 0},    // 690–695 nm
    {313, 0, 0},    // 695–700 nm
    {285, 0, 0},    // 700–705 nm
    {254, 0, 0},    // 705–710 nm
    {219, 0, 0},    // 710–715 nm
    {182, 0, 0},    // 715–720 nm
    {142, 0, 0},    // 720–725 nm
    {98, 0, 0},     // 725–730 nm
}};

// Σ of the first k steps, k = 0 … 70, in the same units: a band's colour is a difference.
constexpr std::array<std::array<double, 3>, spectrum_steps + 1> cumulative_spectrum = [] {
  std::array<std::array<double, 3>, spectrum_steps + 1> sum{};
  for (int k = 0; k < spectrum_steps; ++k)
    for (int c = 0; c < 3; ++c) sum[k + 1][c] = sum[k][c] + spectrum_colour[k][c];
  return sum;
}();

// The colour of the spectrum from 0 up to x (0 … 1 over 380 … 730 nm): the cumulative sum,
// linear within a 5 nm step (each step's colour is spread evenly over it).
Color spectrum_up_to(double x) {
  const double s = std::clamp(x, 0.0, 1.0) * spectrum_steps;
  const int k = std::min(static_cast<int>(s), spectrum_steps - 1);
  const double f = s - k;
  const auto& a = cumulative_spectrum[k];
  const auto& b = cumulative_spectrum[k + 1];
  return Color(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])) * 1e-4;
}

}  // namespace

Color dispersion_hue(int band, int bands) {
  return spectrum_up_to(double(band + 1) / bands) - spectrum_up_to(double(band) / bands);
}

Color spectrum_total() { return spectrum_up_to(1.0); }

}  // namespace solidray
