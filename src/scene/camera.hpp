#pragma once

#include "core/ray.hpp"
#include "core/vec3.hpp"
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
struct Camera {
  Vec3 eye{0, 0, 0};
  Vec3 view{0, 0, 1};
  Vec3 right{0.665, 0, 0};
  Vec3 up{0, 0.5, 0};
  bool orthographic = false;
  bool spherical = false;
  double half_angle_h = 0, half_angle_v = 0;  // spherical: half the angles, in radians

  // The notes' camera from eye, view direction, up direction and the two fields of view
  // (degrees). `up_hint` need not be perpendicular to the view; it is orthogonalised.
  static Camera from_fields_of_view(const Vec3& eye, const Vec3& view, const Vec3& up_hint, double horizontal_fov,
                                    double vertical_fov);

  // The ray through image position (px, py) in pixels, (0, 0) being the top-left corner of
  // a width×height image: pixel (i, j)'s centre is (i + 0.5, j + 0.5). Unit direction.
  Ray ray_through(double px, double py, int width, int height) const {
    const double sx = 2.0 * px / width - 1.0;   // −1 at the left edge, +1 at the right
    const double sy = 1.0 - 2.0 * py / height;  // +1 at the top, −1 at the bottom
    if (orthographic) return {eye + sx * right + sy * up, view};
    if (spherical) [[unlikely]]
      return spherical_ray(sx, sy);
    return {eye, normalize(view + sx * right + sy * up)};
  }

 private:
  Ray spherical_ray(double sx, double sy) const;
};

// POV-Ray's perspective or orthographic camera, converted with POV-Ray 3.7's fixed modifier order
// (right → direction → angle → up → sky → location → look_at → transforms), so that each
// pixel's ray is the one POV-Ray traces.
Camera camera_from_povray(const CameraDesc& desc);

}  // namespace solidray
