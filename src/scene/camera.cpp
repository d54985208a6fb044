#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace solidray {

namespace {
double tan_half_degrees(double degrees) { return std::tan(degrees * std::numbers::pi / 360.0); }

// The omnimax lens (camera.hpp): the angle off the view at the distance ρ from the image
// circle's centre (1 at its rim), fitted to POV-Ray 3.7's rays.
double omnimax_theta(double rho) {
  const double rho2 = rho * rho;
  return rho * (1.411269 + rho2 * (-0.09439 + rho2 * 0.25674));
}
// The ρ where the lens looks 45° off the view: the bottom of the omnimax frame.
constexpr double omnimax_frame_bottom = 0.5582906057151603;

}  // namespace

Projection projection_of(const CameraDesc& desc) {
  if (desc.orthographic) return Projection::orthographic;
  if (!desc.type) return Projection::perspective;
  const std::string& t = *desc.type;
  if (t == "spherical") return Projection::spherical;
  if (t == "fisheye") return Projection::fisheye;
  if (t == "ultra_wide_angle") return Projection::ultra_wide_angle;
  if (t == "panoramic") return Projection::panoramic;
  if (t == "omnimax") return Projection::omnimax;
  if (t == "mesh_camera" && desc.mesh_camera) return Projection::mesh;
  if (t == "cylinder") {
    switch (desc.cylinder_type) {
      case 1:
        return Projection::cylinder_1;
      case 2:
        return Projection::cylinder_2;
      case 3:
        return Projection::cylinder_3;
      case 4:
        return Projection::cylinder_4;
      default:
        break;
    }
  }
  return Projection::perspective;
}

Camera Camera::from_fields_of_view(const Vec3& eye, const Vec3& view, const Vec3& up_hint, double horizontal_fov,
                                   double vertical_fov) {
  const Vec3 v = normalize(view);
  // Left-handed: right = up × view (the usual formula on left-handed coordinates).
  const Vec3 r = normalize(cross(up_hint, v));
  const Vec3 u = cross(v, r);
  return {eye, v, r * tan_half_degrees(horizontal_fov), u * tan_half_degrees(vertical_fov)};
}

std::optional<Ray> Camera::projected_ray(double px, double py, int width, int height) const {
  if (projection == Projection::mesh) {  // its first ray: it depends on the pixel, not on (sx, sy)
    Ray ray;
    if (!mesh->ray(0, px, py, width, height, ray)) return std::nullopt;
    return ray;
  }
  const double sx = 2.0 * px / width - 1.0, sy = 1.0 - 2.0 * py / height;  // as ray_through's
  switch (projection) {
    case Projection::perspective:
      return Ray{eye, normalize(view + sx * right + sy * up)};
    case Projection::orthographic: {
      // sx·right + sy·up, computed as (px − W/2)·(2·right/W) + (H/2 − py)·(2·up/H): the
      // same point, rounded as POV-Ray 3.7 rounds it (measured: pixel centres that should
      // land exactly on image-map texel boundaries land on the same side as POV-Ray's, and
      // exactly on them whenever the pixel's width in scene units is a binary fraction;
      // 2p/W − 1 lands a rounding below for W = 72 or 100).
      auto step = [](const Vec3& half_axis, int n) {
        return Vec3(2 * half_axis.x / n, 2 * half_axis.y / n, 2 * half_axis.z / n);
      };
      return Ray{eye + (px - 0.5 * width) * step(right, width) + (0.5 * height - py) * step(up, height), view};
    }
    case Projection::spherical: {
      const double a = sx * half_angle_h, b = sy * half_angle_v;
      const Vec3 around = std::sin(a) * right + std::cos(a) * view;  // right and up are unit here
      return Ray{eye, normalize(std::cos(b) * around + std::sin(b) * up)};
    }
    case Projection::fisheye: {
      // sx·right + sy·up = x·r̂ + y·û; its length is ρ, the fraction of the image circle.
      const Vec3 across = sx * right + sy * up;
      const double rho = length(across);
      if (rho > 1) return std::nullopt;
      if (rho == 0) return Ray{eye, view};
      const double theta = rho * half_angle_h;
      return Ray{eye, normalize(std::sin(theta) / rho * across + std::cos(theta) * view)};
    }
    case Projection::omnimax: {
      // X·r̂ + Y·û, ρ its length: as the fisheye, with the lens's θ(ρ) and the frame's cut.
      const double y = sy * scale_v + offset_v;
      const Vec3 across = sx * right + y * up;
      const double rho = length(across);
      if (rho > 1) return std::nullopt;
      if (rho == 0) return Ray{eye, view};
      const double theta = omnimax_theta(rho);
      const double s = std::sin(theta) / rho, c = std::cos(theta);
      if (y * s < -c) return std::nullopt;  // more than 45° below the view
      return Ray{eye, normalize(s * across + c * view)};
    }
    case Projection::ultra_wide_angle: {
      const double a = sx * half_angle_h, b = sy * half_angle_v;
      return Ray{eye, normalize(std::sin(a) * right + std::sin(b) * up + std::cos(a) * std::cos(b) * view)};
    }
    case Projection::panoramic: {
      constexpr double quarter_turn = std::numbers::pi / 2;
      const double a = sx * quarter_turn;
      return Ray{eye, normalize(std::cos(a) * view + std::sin(a) * right + std::tan(sy * quarter_turn) * up)};
    }
    case Projection::cylinder_1: {
      const double a = sx * half_angle_h;
      return Ray{eye, normalize(std::cos(a) * view + std::sin(a) * right + sy * up)};
    }
    case Projection::cylinder_2: {
      const double a = sy * half_angle_h;
      return Ray{eye, normalize(std::cos(a) * view + std::sin(a) * up + sx * right)};
    }
    case Projection::cylinder_3: {
      const double a = sx * half_angle_h;
      return Ray{eye + sy * up, normalize(std::cos(a) * view + std::sin(a) * right)};
    }
    case Projection::cylinder_4: {
      const double a = sy * half_angle_h;
      return Ray{eye + sx * right, normalize(std::cos(a) * view + std::sin(a) * up)};
    }
    case Projection::mesh:
      break;  // above
  }
  return std::nullopt;
}

void Camera::perturb(Ray& ray, double sx, double sy) const {
  // In scene coordinates, not the camera's frame (measured: see `normal` in camera.hpp).
  ray.direction = normalize(normal->perturb(normalize(ray.direction), Vec3(sx / 2, sy / 2, 0)));
}

Camera camera_from_povray(const CameraDesc& desc) {
  const Projection projection = projection_of(desc);
  Vec3 direction = desc.direction, up = desc.up, right = desc.right;
  // Only the perspective and orthographic cameras' angle sets the direction's length; the others
  // sweep their angle directly.
  if (desc.angle && (projection == Projection::perspective || projection == Projection::orthographic))
    direction = normalize(direction) * (0.5 * length(right) / tan_half_degrees(*desc.angle));
  // The vertical_angle extension is a perspective camera's field of view across up (a
  // spherical camera's vertical angle below; the other projections ignore it, warned).
  if (desc.vertical_angle && projection == Projection::perspective)
    up = normalize(up) * (2.0 * length(direction) * tan_half_degrees(*desc.vertical_angle));
  if (desc.look_at) {
    const double ld = length(direction), lu = length(up), lr = length(right);
    // Left-handed only when up × direction points along right: POV-Ray takes 0 (an up
    // along the direction, as `up z` with the default direction) as right-handed too.
    const double handedness = dot(cross(up, direction), right) > 0 ? 1.0 : -1.0;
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
  const double ld = length(direction), lr = length(right), lu = length(up);
  // Perspective: POV-Ray's ray is normalize(direction + x0·right + y0·up) with x0, y0 in
  // [−0.5, 0.5]; dividing by |direction| gives the same ray with a unit view vector and
  // half-axes. The other projections (camera.hpp) keep what their formula needs.
  Camera c{location, direction / ld, right / (2 * ld), up / (2 * ld), projection};
  // Perspective cameras only: POV-Ray 3.7's orthographic focal blur sends every pixel's lens
  // rays to one focal point (its renders of a half-plane come out a flat 50 % grey), and its
  // other projections were not measured.
  if (desc.aperture != 0 && desc.blur_samples_max > 0 && projection == Projection::perspective) {
    FocalBlur& fb = c.focal_blur;
    fb.enabled = true;
    // The lens: R = |aperture|/4 (measured), across unit right and up made perpendicular.
    const double radius = std::abs(desc.aperture) / 4;
    const Vec3 ru = normalize(right);
    const Vec3 uu = normalize(up - dot(up, ru) * ru);
    fb.lens_u = ru * radius;
    fb.lens_v = uu * radius;
    // The focal plane lies |focal_point − location| from the eye (measured; POV-Ray's
    // documentation says through the focal point), both moved by the camera's transformations.
    fb.focal_distance = length(t.point(desc.focal_point) - location);
    fb.max_samples = desc.blur_samples_max;
    fb.min_samples = std::min(desc.blur_samples_min.value_or(desc.blur_samples_max < 7 ? 4 : 7), fb.max_samples);
    fb.square_lens = desc.blur_samples_max == 4;
    const double z = normal_quantile_two_sided(desc.confidence);
    fb.quantile_squared = z * z;
    fb.variance = desc.variance;
    if (desc.bokeh) {
      // The pigment's grey at the cell centres of the unit square (focal_blur.hpp).
      constexpr int n = BokehLens::cells;
      std::vector<double> weights(std::size_t(n) * n);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Color c = desc.bokeh->at(Vec3((i + 0.5) / n, (j + 0.5) / n, 0)).rgb;
          weights[std::size_t(j) * n + i] = 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
        }
      fb.bokeh = BokehLens::from_weights(weights);  // null (the disc) if black everywhere
    }
  }
  if (desc.normal && desc.normal->active() && projection != Projection::mesh)
    c.normal = std::make_shared<const Normal>(*desc.normal);
  // POV-Ray's angle for the projections that sweep one: 90° unless written.
  const double half_angle = desc.angle.value_or(90.0) * std::numbers::pi / 360.0;
  switch (projection) {
    case Projection::perspective:
      break;
    case Projection::orthographic:
      // POV-Ray's ray starts at location + x0·right + y0·up and runs along direction, so the
      // half-axes are half of right and up, in scene units.
      c.right = right / 2;
      c.up = up / 2;
      break;
    case Projection::spherical: {
      // Only the frame counts: unit axes (right keeps its handedness), the two angles.
      c.right = right / lr;
      c.up = up / lu;
      const double h = desc.angle.value_or(360.0);
      c.half_angle_h = h * std::numbers::pi / 360.0;
      c.half_angle_v = desc.angle2.value_or(desc.vertical_angle.value_or(h / 2)) * std::numbers::pi / 360.0;
      break;
    }
    case Projection::fisheye:
      c.right = right;  // sx·right = 2·x0·|R|·r̂
      c.up = up;
      c.half_angle_h = half_angle;
      break;
    case Projection::omnimax: {
      // Fit the image to the frame from Y = −c to 1 across X = ±1 (camera.hpp): the width
      // spans the circle unless the image is wider than the frame, a = |R| / |U|.
      const double aspect = lr / lu;
      const double m = std::max(1.0, aspect * (1 + omnimax_frame_bottom) / 2);
      c.right = right / lr * m;
      c.up = up / lu;
      c.scale_v = m / aspect;
      c.offset_v = std::max(0.0, 1 - c.scale_v);
      break;
    }
    case Projection::ultra_wide_angle:
      c.right = right / lr;
      c.up = up / lu;
      c.half_angle_h = half_angle;
      c.half_angle_v = half_angle * lu / lr;  // the vertical angle is A·|U|/|R|
      break;
    case Projection::panoramic:
      c.right = right / ld;
      c.up = up / ld;
      break;
    case Projection::cylinder_1:
    case Projection::cylinder_3:
      c.right = right / lr;
      c.up = up / 2;
      c.half_angle_h = half_angle;
      break;
    case Projection::cylinder_2:
    case Projection::cylinder_4:
      c.right = right / 2;
      c.up = up / lu;
      c.half_angle_h = half_angle;
      break;
    case Projection::mesh: {
      // Only two numbers of the camera count (mesh_camera.hpp): the location's z, the offset
      // of every ray's start along its face's normal, and whether the direction's z is
      // negative, which reverses the rays; both after look_at and the transformations.
      const MeshCameraDesc& m = *desc.mesh_camera;
      MeshCamera::Settings settings;
      settings.rays_per_pixel = m.rays_per_pixel;
      settings.distribution = m.distribution;
      settings.max_distance = m.max_distance;
      settings.smooth = m.smooth;
      settings.offset = location.z;
      settings.reversed = direction.z < -1e-10;
      std::vector<MeshCamera::Placed> meshes;
      for (const MeshCameraDesc::Mesh& mesh : m.meshes) meshes.push_back({mesh.data, mesh.world_from_object});
      c.mesh = std::make_shared<const MeshCamera>(settings, meshes);
      c.eye = c.mesh->first_origin();
      break;
    }
  }
  return c;
}

}  // namespace solidray
