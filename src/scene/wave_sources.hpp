#pragma once

// The wave sources of the ripples and waves patterns, and those patterns' values and slopes.
//
// POV-Ray 3.7 places the sources at fixed points, the same in every run and for every scene:
// source i is the same point whatever number_of_waves is (a count of n uses sources 0 … n−1).
// The table below was measured from POV-Ray's renders, not taken from its code: 16-bit linear
// renders of a ripples pigment (and of a waves pigment, for the frequencies) on the planes
// z = 0 and z = 0.7 with number_of_waves 1, 2, …, 16; the difference of consecutive counts
// isolates one source's rings, whose centre (and frequency) was fitted by least squares to
// the images' quantisation (10⁻⁵). The first ten were then refined together against
// POV-Ray's parse-time values of `function { pattern { ripples } }` and `… { waves }` at 400
// points, printed with 15 digits (parse-time functions always use the first ten sources):
// the formulas below with these numbers reproduce all 400 to 4·10⁻¹⁶. Every centre lies on
// the unit sphere; each `waves` frequency factor lies between 0.16 and 1.

#include <array>

#include "core/vec3.hpp"

namespace solidray {

struct WaveSource {
  Vec3 centre;
  double frequency;  // waves only: the source's factor on the pattern's frequency
};

inline constexpr std::array<WaveSource, 16> measured_wave_sources = {{
    {{-0.604378213257758, 0.492048408033981, -0.626590248480285}, 0.919115878780564},   // 0
    {{-0.552573104174575, -0.246075338735933, -0.796310173367685}, 0.960041199987880},  // 1
    {{-0.444551085054766, 0.623328984838577, 0.643300326003913}, 0.433169652394216},    // 2
    {{0.496586066909882, 0.668948163268810, 0.553091884780694}, 0.709301126133064},     // 3
    {{-0.064371814202768, -0.805951577862063, -0.588471174891257}, 0.689189428388380},  // 4
    {{0.246190214406054, -0.914556783479856, -0.320899155688639}, 0.991444746238684},   // 5
    {{-0.666088952185448, -0.591878563144793, -0.453878038977595}, 0.782972808008128},  // 6
    {{-0.520489202475065, -0.386027135586192, -0.761625919134840}, 0.400667439802276},  // 7
    {{0.137949447339592, -0.704642106681869, -0.696024030813333}, 0.229672231208248},   // 8
    {{0.564896730962044, 0.722040514064614, -0.399436076735320}, 0.168513138218344},    // 9
    // From the renders alone (number_of_waves 11 to 16): to about 10⁻⁷.
    {{-0.0340096, 0.2758742, 0.9605921}, 0.309295065},    // 10
    {{0.4967990, 0.4857497, 0.7191925}, 0.792006319},     // 11
    {{-0.8127748, -0.5570763, -0.1704816}, 0.940631336},  // 12
    {{-0.6524513, 0.4490261, 0.6104777}, 0.345490001},    // 13
    {{0.4369213, 0.1093949, -0.8928229}, 0.965046078},    // 14
    {{-0.8553563, -0.1519845, -0.4952441}, 0.704723357},  // 15
}};

// Source i: the measured one, or for i beyond the table solidray's own pseudo-random point
// on the unit sphere and frequency in [0.5, 1.5) (a number_of_waves above the table's size
// is warned about where it is read).
WaveSource wave_source(int i);

// The ripples value at p (pattern space) with `count` sources, the pattern's frequency F and
// phase φ, before the pattern's usual frequency, phase and wave: ½·(1 + (1/n)·Σ sin(2π(dᵢF + φ)))
// with dᵢ = |p − sᵢ|. The waves value: ½ + (0.2/n)·Σ sin(2π(dᵢfᵢF + φ))/fᵢ, fᵢ the source's
// own frequency. Both measured from POV-Ray's renders (single sources at frequencies 0.1, 0.5
// and 2, phase 0.3; to the images' 16-bit quantisation): F and φ act inside the sines and then
// again in the usual way on the value, as for any pattern.
double ripples_value(const Vec3& p, double frequency, double phase, int count);
double waves_value(const Vec3& p, double frequency, double phase, int count);

// The tilt the ripples normal adds to the unit normal n per unit of amount, in pattern space:
// (1/n)·Σ sin(2π(dᵢF + φ))·(p − sᵢ)/dᵢ; for waves (1/n)·Σ sin(2π(dᵢfᵢF + φ))/fᵢ·(p − sᵢ)/dᵢ.
// The normal is then normalize(n + amount·tilt). Measured from POV-Ray's perturbed normals
// (read back through slope pigments on a plane, 16-bit: to 2·10⁻⁵, counts 1, 3 and 10,
// amounts 0.5 to 1.2, frequencies 1 and 1.5, phases 0 to 0.25); without the 1/fᵢ the waves
// normal was off by 0.05.
Vec3 ripples_slope(const Vec3& p, double frequency, double phase, int count);
Vec3 waves_slope(const Vec3& p, double frequency, double phase, int count);

}  // namespace solidray
