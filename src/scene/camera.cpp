#include "scene/camera.hpp"

#include <cmath>
#include <numbers>

namespace solidray {

namespace {
double tan_half_degrees(double degrees) { return std::tan(degrees * std::numbers::pi / 360.0); }
}  // namespace

Camera Camera::from_fields_of_view(const Vec3& eye, const Vec3& view, const Vec3& up_hint, double horizontal_fov,
                                   double vertical_fov) {
  const Vec3 v = normalize(view);
  // Left-handed: right = up × view (the usual formula on left-handed coordinates).
  const Vec3 r = normalize(cross(up_hint, v));
  const Vec3 u = cross(v, r);
  return {eye, v, r * tan_half_degrees(horizontal_fov), u * tan_half_degrees(vertical_fov)};
}

Ray Camera::spherical_ray(double sx, double sy) const {
  const double a = sx * half_angle_h, b = sy * half_angle_v;
  const Vec3 around = std::sin(a) * right + std::cos(a) * view;  // right and up are unit here
  return {eye, normalize(std::cos(b) * around + std::sin(b) * up)};
}

Camera camera_from_povray(const CameraDesc& desc) {
  const bool spherical = desc.type == "spherical";
  Vec3 direction = desc.direction, up = desc.up, right = desc.right;
  if (desc.angle && !spherical) direction = normalize(direction) * (0.5 * length(right) / tan_half_degrees(*desc.angle));
  if (desc.vertical_angle) up = normalize(up) * (2.0 * length(direction) * tan_half_degrees(*desc.vertical_angle));
  if (desc.look_at) {
    const double ld = length(direction), lu = length(up), lr = length(right);
    const double handedness = dot(cross(up, direction), right) < 0 ? -1.0 : 1.0;
    const Vec3 d = normalize(*desc.look_at - desc.location);
    const Vec3 sky_cross = cross(desc.sky, d);
    // Looking straight along the sky vector leaves right undefined: POV-Ray keeps the old one.
    const Vec3 r = length_squared(sky_cross) > 0 ? normalize(sky_cross) : normalize(right);
    const Vec3 u = cross(d, r);
    direction = d * ld;
    right = r * (lr * handedness);
    up = u * lu;
  }
  if (desc.orthographic && (desc.angle || (!desc.had_right && !desc.had_up))) {
    // POV-Ray's orthographic camera with `angle`, or with neither right nor up written,
    // shows the area a perspective camera would show at the look_at distance: the view is
    // |right|·k by |up|·k with k = |look_at − location| / |direction|. With `angle`,
    // |direction| = |right| / (2·tan(angle/2)) (above), so the width is 2·dist·tan(angle/2).
    const double dist = length(desc.look_at.value_or(Vec3(0, 0, 1)) - desc.location);
    const double k = dist / length(direction);
    if (dist > 0) {
      right = right * k;
      up = up * k;
    }
  }
  const Transform& t = desc.transform;
  const Vec3 location = t.point(desc.location);
  direction = t.vector(direction);
  right = t.vector(right);
  up = t.vector(up);
  // POV-Ray's ray is normalize(direction + x0·right + y0·up) with x0, y0 in [−0.5, 0.5];
  // dividing by |direction| gives the same ray with a unit view vector and half-axes.
  const double ld = length(direction);
  // Orthographic: POV-Ray's ray starts at location + x0·right + y0·up and runs along
  // direction, so the half-axes are half of right and up, in scene units.
  if (desc.orthographic) return {location, direction / ld, right / 2, up / 2, true};
  if (spherical) {
    // Only the frame counts: unit axes (right keeps its handedness), the two angles.
    Camera c{location, direction / ld, normalize(right), normalize(up)};
    c.spherical = true;
    const double h = desc.angle.value_or(360.0);
    c.half_angle_h = h * std::numbers::pi / 360.0;
    c.half_angle_v = desc.angle2.value_or(h / 2) * std::numbers::pi / 360.0;
    return c;
  }
  return {location, direction / ld, right / (2 * ld), up / (2 * ld)};
}

}  // namespace solidray
