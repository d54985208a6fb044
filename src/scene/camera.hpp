#pragma once

#include <memory>
#include <optional>

#include "core/ray.hpp"
#include "core/vec3.hpp"
#include "scene/focal_blur.hpp"
#include "scene/material.hpp"
#include "scene/mesh_camera.hpp"
#include "scene/scene_description.hpp"

namespace solidray {

// The camera of the ray casting notes: an eye, a unit view direction, and the view plane's
// half-axes `right` and `up` at unit distance (|right| = tan(horizontal fov / 2), likewise
// up). Rays pass through pixel centres in equal steps across the view plane — not equal
// angles. The frame may be left- or right-handed (POV-Ray's `right -x`).
//
// An orthographic camera casts parallel rays along `view` from points on the plane through
// `eye`: there `right` and `up` are the half-axes of the visible rectangle in scene units
// (not at unit distance), and the ray through (sx, sy) starts at eye + sx·right + sy·up.
//
// A spherical camera (POV-Ray's `spherical`, an equirectangular view) turns the image's
// columns into equal steps of longitude and its rows into equal steps of latitude: the pixel
// at (sx, sy) ∈ [−1, 1]² looks along cos(b)·(sin(a)·r̂ + cos(a)·view) + sin(b)·û with
// a = sx·h/2 and b = sy·v/2 for the horizontal and vertical angles h and v (r̂, û the unit
// right and up; fitted to POV-Ray's rays to 2·10⁻⁵, the 16-bit test image's resolution).
//
// POV-Ray's other projections, each fitted the same way to POV-Ray 3.7's own rays (a hollow
// sphere around the eye whose colour encodes where a ray meets it, read back from a 16-bit
// render with stretched right/up/direction, an angle and a turned look_at: every pixel
// agrees to 1.5·10⁻⁵, the image's resolution). In POV-Ray's terms x0 = sx/2, y0 = sy/2;
// R, U, D are POV-Ray's right, up and direction after look_at (their lengths kept), r̂, û, d̂
// the same unit length, A the angle (default 90°):
// - fisheye: x = 2·x0·|R|, y = 2·y0·|U|, ρ = √(x² + y²); no ray where ρ > 1; else
//   θ = ρ·A/2 and the ray runs along sin θ·(x·r̂ + y·û)/ρ + cos θ·d̂. A circle of the
//   image when |R| : |U| is the image's aspect ratio.
// - ultra_wide_angle: a = x0·A, b = y0·A·|U|/|R|: along sin a·r̂ + sin b·û + cos a·cos b·d̂
//   (a point of the quartic x² + y² + z² = x²y² + 1 of POV-Ray's documentation).
// - panoramic: along cos(π·x0)·D + sin(π·x0)·R + tan(π·y0)·U, the lengths kept (the axes of
//   an ellipsoid); the angle is not used.
// - cylinder 1 (vertical cylinder, fixed eye): a = x0·A; along cos a·d̂ + sin a·r̂ + y0·U.
// - cylinder 2 (horizontal, fixed eye): a = y0·A; along cos a·d̂ + sin a·û + x0·R.
// - cylinder 3 (vertical, the eye moves along the axis): from eye + y0·U, along
//   cos a·d̂ + sin a·r̂ with a = x0·A.
// - cylinder 4 (horizontal, moving eye): from eye + x0·R, along cos a·d̂ + sin a·û, a = y0·A.
// - omnimax (a 180° fisheye for a tilted dome's film frame: the view is drawn below the
//   image's centre and what lies more than 45° below it is cut off): with a = |R|/|U|,
//   m = max(1, a·(1 + c)/2) and v = m/a, the image point is X = 2·x0·m and
//   Y = 2·y0·v + max(0, 1 − v). So the image is as wide as the unit circle and centred on
//   it while a ≤ 1, keeps its top edge on the circle's top while 1 < a ≤ 2/(1 + c), and
//   beyond that is as tall as the frame from Y = −c to 1 (the circle's sides then black).
//   ρ = √(X² + Y²); no ray where ρ > 1; else θ = 1.411269·ρ − 0.09439·ρ³ + 0.25674·ρ⁵
//   (a lens's quintic, θ(1) ≈ 90.16°) and the ray runs along sin θ·(X·r̂ + Y·û)/ρ + cos θ·d̂,
//   but there is no ray where that dips more than 45° below the view (its û part below
//   −(its d̂ part); so also at the rim's sides, past 90°). c = 0.5582906… is the ρ where
//   θ = 45°, the frame's bottom. The length of D and the angle are not used. (The lens: a
//   least-squares fit over 125 000 pixels gives 1.4112689, −0.0943896, 0.2567396 and no
//   ρ⁷, ρ⁹ or even terms; these rounded decimals fit it as well, to the colours' noise.)
// The fisheye and omnimax are the ones with pixels that have no ray; POV-Ray draws them black.
//
// mesh_camera (scene/mesh_camera.hpp): each pixel's rays start on faces of the camera's
// meshes; `eye` is then only a point among their starts, and view, right and up are not used.
enum class Projection {
  perspective,
  orthographic,
  spherical,
  fisheye,
  ultra_wide_angle,
  panoramic,
  cylinder_1,
  cylinder_2,
  cylinder_3,
  cylinder_4,
  omnimax,
  mesh,
};

// How each projection stores its frame. `view` is always the unit view direction.
// - perspective: right, up are the view plane's half-axes at unit distance.
// - orthographic: right, up are the half-axes of the visible rectangle, in scene units.
// - spherical, ultra_wide_angle: unit right and up; half_angle_h/v the half angles.
// - fisheye: right = r̂·|R|, up = û·|U| (so that x·r̂ + y·û = sx·right + sy·up);
//   half_angle_h = A/2.
// - panoramic: right = R/|D|, up = U/|D| (the ellipsoid's axes relative to the view's).
// - cylinder 1, 3: right unit, up = U/2; cylinder 2, 4: up unit, right = R/2. half_angle_h
//   is A/2, the angle swept by sx (1, 3) or sy (2, 4) from 0 to 1.
// - omnimax: right = r̂·m (so that X·r̂ = sx·right), up = û (unit); Y = sy·scale_v + offset_v
//   (scale_v = v, offset_v = max(0, 1 − v)).
struct Camera {
  Vec3 eye{0, 0, 0};
  Vec3 view{0, 0, 1};
  Vec3 right{0.665, 0, 0};
  Vec3 up{0, 0.5, 0};
  Projection projection = Projection::perspective;
  double half_angle_h = 0, half_angle_v = 0;  // in radians; see above
  double scale_v = 1, offset_v = 0;           // omnimax: Y = sy·scale_v + offset_v
  // Focal blur (scene/focal_blur.hpp), perspective cameras only; when
  // enabled the renderer traces lens rays (FocalBlur::through_lens) instead of ray_through's.
  FocalBlur focal_blur;
  // The camera's `normal { … }` (null: none). POV-Ray 3.7 perturbs each camera ray's unit
  // direction, in scene coordinates, as a surface normal would be perturbed by the normal
  // pattern evaluated at the image point (x0, y0, 0), x0 = sx/2 and y0 = sy/2 in [−½, ½]
  // (whatever the lengths of right and up, as measured: an onion normal's rings sit at
  // |(x0, y0)| = k·scale). The tilt does not turn with the camera: with a camera turned by
  // look_at, POV-Ray's renders through gradient and waves normals are identical to
  // solidray's this way, and 4–5 dB apart when the tilt is taken in the camera's frame.
  std::shared_ptr<const Normal> normal;
  // The mesh camera's faces (Projection::mesh only).
  std::shared_ptr<const MeshCamera> mesh;

  // Whether the renderer must trace pixel by pixel (focal blur, a camera normal, or a mesh
  // camera that averages rays or limits their length), not in packets of ray_through's rays.
  bool needs_pixel_rays() const { return focal_blur.enabled || normal || (mesh && !mesh->single_plain_ray()); }

  // `ray` (through image position sx, sy ∈ [−1, 1]) perturbed by the camera normal.
  void perturb(Ray& ray, double sx, double sy) const;

  // ray_through's ray with the camera normal's perturbation (none without a normal).
  bool perturbed_ray_through(double px, double py, int width, int height, Ray& out) const {
    if (!ray_through(px, py, width, height, out)) return false;
    if (normal) perturb(out, 2.0 * px / width - 1.0, 1.0 - 2.0 * py / height);
    return true;
  }

  // The notes' camera from eye, view direction, up direction and the two fields of view
  // (degrees). `up_hint` need not be perpendicular to the view; it is orthogonalised.
  static Camera from_fields_of_view(const Vec3& eye, const Vec3& view, const Vec3& up_hint, double horizontal_fov,
                                    double vertical_fov);

  // The ray through image position (px, py) in pixels, (0, 0) being the top-left corner of
  // a width×height image: pixel (i, j)'s centre is (i + 0.5, j + 0.5). Unit direction.
  // Empty where the projection casts no ray (a fisheye's corners, an omnimax frame's
  // outside): that pixel is black.
  std::optional<Ray> ray_through(double px, double py, int width, int height) const {
    Ray ray;
    if (!ray_through(px, py, width, height, ray)) return std::nullopt;
    return ray;
  }

  // The same ray written into `out` (false, `out` unchanged: no ray). The packet loop's
  // form: building the ray where it is used keeps its components from being stored in
  // pieces and then reloaded as wider words, which the processor cannot forward (a stall of
  // ~10 cycles per pixel, a third of an empty scene's per-pixel time).
  bool ray_through(double px, double py, int width, int height, Ray& out) const {
    const double sx = 2.0 * px / width - 1.0;   // −1 at the left edge, +1 at the right
    const double sy = 1.0 - 2.0 * py / height;  // +1 at the top, −1 at the bottom
    if (projection == Projection::perspective) [[likely]] {
      out.origin = eye;
      out.direction = normalize(view + sx * right + sy * up);
      return true;
    }
    const std::optional<Ray> ray = projected_ray(px, py, width, height);
    if (!ray) return false;
    out = *ray;
    return true;
  }

 private:
  // The other projections' ray through (px, py), out of line: the perspective path above
  // stays as short as it was (the orthographic one is here for its rounding, camera.cpp).
  std::optional<Ray> projected_ray(double px, double py, int width, int height) const;
};

// POV-Ray's camera of any projection above, converted with POV-Ray 3.7's fixed modifier order
// (right → direction → angle → up → sky → location → look_at → transforms), so that each
// pixel's ray is the one POV-Ray traces.
// Focal blur is set up when the aperture is not 0 and blur_samples is given (POV-Ray's
// rule); for a projection other than perspective it is not drawn (the builder warns).
Camera camera_from_povray(const CameraDesc& desc);

// The projection a camera description draws (perspective for an unknown type).
Projection projection_of(const CameraDesc& desc);

}  // namespace solidray
