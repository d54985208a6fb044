#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/ray.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "geometry/mesh.hpp"

namespace solidray {

// POV-Ray 3.7's `mesh_camera { rays_per_pixel distribution [max_distance] mesh { … }… [smooth] }`:
// every camera ray starts on a face of a mesh and runs along the face's normal. What follows
// was measured from POV-Ray 3.7's own rays (16-bit renders of a hollow sphere and planes whose
// colours encode where a ray meets them; docs/scene-language.md has the probes).
//
// A face's normal N is POV-Ray's outside of a mesh triangle, −(b − a) × (c − a) in the mesh's
// space, carried to the world by the inverse transpose of the mesh's transformation and made
// unit (a mirror does not turn it over). The ray of a face starts at P + z·N, where P is the
// face's centroid and z the camera's `location` z after the camera's look_at and
// transformations (its x and y are not used), and runs along N, or along −N when the camera's
// `direction` z (after look_at and transformations) is below −10⁻¹⁰: the offset follows N,
// not the reversed ray, so `location <0,0,0.01> direction -z` starts a baking ray outside
// the face and looks back at it.
//
// The pixel at (px, py) in pixels (its centre at (i + ½, j + ½)) takes the face in column
// ⌊px⌋ and row max(⌊py⌋ − 1, 0): POV-Ray draws the top two image rows from the first row of
// faces and never reaches the last (the same at every image size and with antialiasing).
// - distribution 0: ray k of a pixel comes from mesh k (rays_per_pixel ≤ the meshes), face
//   row·width + column; the pixel is the mean of the rays whose mesh has that face, black
//   when none has.
// - distribution 1: the meshes' faces are summed into one list, the pixel's face is
//   row·width + column of it. POV-Ray 3.7 draws only the first ray of each pixel whatever
//   rays_per_pixel says (a ray k would come from face k·width·height + pixel, and a probe
//   whose first rays have no face stays black), and so does this.
// - distribution 2: the image is cut into one band of columns per mesh, mesh m = ⌊px·n/width⌋
//   for n meshes, and the face is row·⌊width/n⌋ + column with the column counted from the
//   image's left edge, not the band's (so a band after the first starts that many faces into
//   its mesh's rows).
// - distribution 3: the pixel is mapped to the uv point u = X/width, v = 1 − Y/height with
//   X = min(px − ½, width − 1.5) and Y = max(py − ½, ½) (POV-Ray's clamps of the right
//   column and the top row); the ray starts at the point of the first mesh's first face (in
//   order) whose uv triangle holds it, edges included, at the same barycentric weights, and
//   runs along the face's N — or with `smooth`, along the weights' mix of the unit vertex
//   normals (as a smooth triangle's), carried to the world as N is and made unit, the offset
//   following that normal too. No face there: no ray. Only the first mesh is looked at.
// Pixels without a ray are black, not the background.
// With max_distance > 10⁻¹⁰ a ray sees nothing farther than that from its start (the rest of
// the scene is the background there).
class MeshCamera {
 public:
  struct Placed {  // one mesh of the camera: its buffers and its transformation
    std::shared_ptr<const MeshData> data;
    Transform world_from_object;
  };
  struct Settings {
    int rays_per_pixel = 1;
    int distribution = 0;  // 0 to 3, above
    double max_distance = 0;  // ≤ 10⁻¹⁰: no limit
    bool smooth = false;
    double offset = 0;       // the camera's location z
    bool reversed = false;   // the camera's direction z < −10⁻¹⁰
  };

  MeshCamera(const Settings& settings, const std::vector<Placed>& meshes);

  // How many rays a pixel averages (k in ray() runs below it).
  int rays_per_pixel() const { return rays_per_pixel_; }
  // The limit of a ray's length, or 0 for none.
  double max_distance() const { return max_distance_; }
  // Whether every pixel is one ray traced the ordinary way (no averaging, no limit).
  bool single_plain_ray() const { return rays_per_pixel_ == 1 && max_distance_ == 0; }
  // A point among the rays' starts (the first face's), for what needs one eye.
  Vec3 first_origin() const { return first_origin_; }

  // Ray k of the pixel at (px, py) in a width×height image (pixel units, as
  // Camera::ray_through); false where that ray has no face.
  bool ray(int k, double px, double py, int width, int height, Ray& out) const;

 private:
  // Distribution 3: the uv face holding (u, v), its weights; false if none.
  bool uv_ray(double u, double v, Ray& out) const;

  struct UvFace {
    double ua, va, ub, vb, uc, vc;  // the uv corners
    Vec3 a, b, c;                   // the corners in the world
    Vec3 normal;                    // N (unit, world)
    // smooth only: the unit vertex normals of the mesh's space carried by the inverse
    // transpose, not made unit again (the mix of these is the carried mix, a linear map)
    Vec3 na, nb, nc;
    bool smooth = false;
  };

  int rays_per_pixel_ = 1;
  int distribution_ = 0;
  double max_distance_ = 0;
  double offset_ = 0;
  double sign_ = 1;  // −1: the rays are reversed
  Vec3 first_origin_{0, 0, 0};
  // Distributions 0 and 2: each mesh's face rays; distribution 1: all faces in one list.
  std::vector<std::vector<Ray>> face_rays_;
  // Distribution 3: the first mesh's faces with a uv triangle, a uniform grid over their uv
  // bounds (cells × cells) whose cell c lists faces cell_faces_[cell_start_[c] …
  // cell_start_[c + 1]) in ascending order, so the first face found holding a point is the
  // first in the mesh.
  std::vector<UvFace> uv_faces_;
  double uv_lo_u_ = 0, uv_lo_v_ = 0, uv_cell_u_ = 1, uv_cell_v_ = 1;
  int uv_cells_ = 0;
  std::vector<std::uint32_t> cell_start_, cell_faces_;
};

}  // namespace solidray
