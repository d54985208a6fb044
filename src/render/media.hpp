#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/media.hpp"
#include "scene/scene.hpp"

namespace solidray {

// Participating media along a ray segment, sampled as POV-Ray 3.7's method 3 samples it
// (fitted to its renders; docs/scene-language.md has the measurements).
//
// The segment [0, d] is cut into `intervals` equal intervals (1 for a medium without a
// density block: POV-Ray ignores its intervals) of length Lᵢ = d / intervals.
// Each interval is crossed in Q = max(2, ⌊N/2⌋ + 1) steps of length L = Lᵢ / Q (N: the
// minimum number of samples); step k averages the media over three samples, at
// (k + j/2)·Lᵢ/(Q + 1) from the interval's start for j = 0, 1, 2 (POV-Ray's samples sit there:
// they cover the first Q/(Q+1) of the interval, not all of it — a spike of density probed
// along a box shows them at exactly those places). With the step's mean emission E,
// in-scattered light S and extinction X, and T the transmittance of the steps before it:
//   added += T·(E + S)·L,   T ← T·exp(−X·L).
// So a constant medium gives exactly exp(−σ·d) for what lies behind it, and its emission
// e·L·Σₖ exp(−σ·k·L) (POV-Ray's value; the closed form e·(1 − exp(−σd))/σ is its limit as
// N grows). `jitter J` moves each sample by up to ±J/2 of the samples' spacing, by a hash
// of the ray (`seed`) and the sample: the same for any thread count.
//
// A segment that crosses a spotlight's cone or a cylinder light's beam is cut where it
// crosses, and each piece is sampled so on its own (POV-Ray samples the lit part of a ray
// on its own: a thin beam across a long ray adds the same light for any number of samples,
// scattering·chord exactly).
//
// The media of one segment are sampled together at the same points, with the largest
// intervals, samples and jitter among them; their coefficients add.

// The light of one light source reaching a point, for in-scattering.
class MediaLights {
 public:
  virtual std::size_t count() const = 0;
  // The light of light `i` that reaches `p` (0: none, or the light does not interact with
  // media), and the unit direction from p towards it.
  virtual Color incoming(std::size_t i, const Vec3& p, Vec3& to_light) = 0;
  // Whether light `i` is known to add nothing anywhere on the piece of the ray that holds
  // `p` (one between consecutive cuts, see integrate_media): then incoming() is not asked
  // for it at that piece's samples. Only a light whose every beam boundary along the ray
  // is a cut may say so, from the side of its beam p lies on.
  virtual bool dark(std::size_t i, const Vec3& p) const {
    (void)i, (void)p;
    return false;
  }
  // Media photons (photon_map.hpp): whether there are any, and the light they scatter
  // towards the eye at p for medium m, seen along the unit `dir` (before m's scattering
  // colour and density). Asked once per segment, then per scattering sample.
  virtual bool has_photons() const { return false; }
  virtual Color photon_light(const Vec3& p, const Vec3& dir, const Media& m) {
    (void)p, (void)dir, (void)m;
    return Color(0.0);
  }

 protected:
  ~MediaLights() = default;
};

struct MediaSegment {
  Color transmittance{1.0};  // the share of what lies behind that passes
  Color added{0.0};          // emitted and in-scattered light reaching the segment's start
};

// The media along origin + s·dir for s in [0, length] (dir a unit vector, length finite).
// `lights` may be null when no medium scatters.
// `cuts`: distances along the segment where it is cut into pieces (any order; those outside
// (0, length) are ignored; at most 64 are used).
MediaSegment integrate_media(std::span<const Media* const> media, const Vec3& origin, const Vec3& dir, double length,
                             std::uint64_t seed, MediaLights* lights, std::span<const double> cuts = {});

// Where the ray origin + s·dir (dir a unit vector) crosses the surface of a spotlight's
// falloff cone (its forward half) or a cylinder light's falloff cylinder, for s in
// (0, length): written to `out`, their number returned (0 for other lights).
int light_boundaries(const Light& light, const Vec3& origin, const Vec3& dir, double length, double (&out)[2]);

// Only the transmittance, as shadow rays see it (the same samples, no light added).
Color media_transmittance(std::span<const Media* const> media, const Vec3& origin, const Vec3& dir, double length,
                          std::uint64_t seed);

// POV-Ray's phase functions at cos θ, θ the angle between the light's direction of travel
// and the direction it leaves towards the eye (cos θ = 1: straight on). Scaled as POV-Ray
// scales them, isotropic scattering being 1 (4π times the usual normalisation):
//  - isotropic: 1;  Henyey-Greenstein: (1 − g²) / (1 + g² − 2g·cos θ)^{3/2}, g the eccentricity
//    (both average 1 over the sphere);
//  - Mie haze: a·(1 + 9·((1 + cos θ)/2)⁸), Mie murky: b·(1 + 50·((1 + cos θ)/2)³²),
//    Rayleigh: c·(1 + cos² θ), with a = 0.5766, b = 0.4958, c = 0.7992 measured from POV-Ray's
//    renders (their averages over the sphere are 1.153, 1.247 and 1.066, not 1).
double media_phase(ScatteringType type, double eccentricity, double cos_theta);

// The distance an endless ray is sampled over (POV-Ray's atmospheric media reach past 10⁸).
constexpr double media_endless_length = 1e10;

}  // namespace solidray
