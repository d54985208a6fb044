#include "scene/internal_functions.hpp"

#include <algorithm>
#include <cmath>

#include "scene/internal_functions_families.hpp"
#include "scene/noise.hpp"

namespace solidray {

namespace {

double radius(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// The table, by number: f(x, y, z, P0, …) as POV-Ray 3.7 gives it. The families live in
// their own files (internal_functions_families.hpp); the few one-liners are here.
constexpr InternalFunction table[] = {
    // The coils (internal_functions_helix.cpp) and other closed forms (…_shapes.cpp).
    {24, "f_helical_torus", 13, internal_functions::helical_torus},
    {25, "f_helix1", 10, internal_functions::helix1},
    {26, "f_helix2", 10, internal_functions::helix2},
    {27, "f_hex_x", 4, internal_functions::hex_x},
    {28, "f_hex_y", 4, internal_functions::hex_y},
    {51, "f_poly4", 8, internal_functions::poly4},
    {63, "f_spikes_2d", 7, internal_functions::spikes_2d},
    {64, "f_spiral", 9, internal_functions::spiral},
    {68, "f_superellipsoid", 5, internal_functions::superellipsoid},
    {9, "f_comma", 4, internal_functions::comma},
    {40, "f_mesh1", 8, internal_functions::mesh1},
    {52, "f_polytubes", 9, internal_functions::polytubes},
    {53, "f_quantum", 4, internal_functions::quantum},
    // Bumps around a few centres, less a threshold (internal_functions_fields.cpp).
    {6, "f_blob", 8, internal_functions::blob},
    {7, "f_blob2", 7, internal_functions::blob2},
    {10, "f_cross_ellipsoids", 7, internal_functions::cross_ellipsoids},
    {19, "f_flange_cover", 7, internal_functions::flange_cover},
    {32, "f_isect_ellipsoids", 7, internal_functions::isect_ellipsoids},
    {62, "f_spikes", 8, internal_functions::spikes},
    // Musgrave's fractal noises on solidray's noise (internal_functions_noise.cpp).
    {29, "f_hetero_mf", 9, internal_functions::hetero_mf},
    {58, "f_ridge", 9, internal_functions::ridge},
    {59, "f_ridged_mf", 9, internal_functions::ridged_mf},
    // The algebraic surfaces and curves (internal_functions_algebraic.cpp).
    {0, "f_algbr_cyl1", 8, internal_functions::algbr_cyl1},
    {1, "f_algbr_cyl2", 8, internal_functions::algbr_cyl2},
    {2, "f_algbr_cyl3", 8, internal_functions::algbr_cyl3},
    {3, "f_algbr_cyl4", 8, internal_functions::algbr_cyl4},
    {4, "f_bicorn", 5, internal_functions::bicorn},
    {5, "f_bifolia", 5, internal_functions::bifolia},
    {8, "f_boy_surface", 5, internal_functions::boy_surface},
    {11, "f_crossed_trough", 4, internal_functions::crossed_trough},
    {12, "f_cubic_saddle", 4, internal_functions::cubic_saddle},
    {13, "f_cushion", 4, internal_functions::cushion},
    {14, "f_devils_curve", 4, internal_functions::devils_curve},
    {15, "f_devils_curve_2d", 9, internal_functions::devils_curve_2d},
    {16, "f_dupin_cyclid", 9, internal_functions::dupin_cyclid},
    {18, "f_enneper", 4, internal_functions::enneper},
    {20, "f_folium_surface", 6, internal_functions::folium_surface},
    {21, "f_folium_surface_2d", 9, internal_functions::folium_surface_2d},
    {22, "f_glob", 4, internal_functions::glob},
    {23, "f_heart", 4, internal_functions::heart},
    {30, "f_hunt_surface", 4, internal_functions::hunt_surface},
    {31, "f_hyperbolic_torus", 6, internal_functions::hyperbolic_torus},
    {33, "f_kampyle_of_eudoxus", 6, internal_functions::kampyle_of_eudoxus},
    {34, "f_kampyle_of_eudoxus_2d", 9, internal_functions::kampyle_of_eudoxus_2d},
    {35, "f_klein_bottle", 4, internal_functions::klein_bottle},
    {36, "f_kummer_surface_v1", 4, internal_functions::kummer_surface_v1},
    {37, "f_kummer_surface_v2", 7, internal_functions::kummer_surface_v2},
    {38, "f_lemniscate_of_gerono", 4, internal_functions::lemniscate_of_gerono},
    {39, "f_lemniscate_of_gerono_2d", 9, internal_functions::lemniscate_of_gerono_2d},
    {41, "f_mitre", 4, internal_functions::mitre},
    {42, "f_nodal_cubic", 4, internal_functions::nodal_cubic},
    {43, "f_odd", 4, internal_functions::cushion},
    {44, "f_ovals_of_cassini", 7, internal_functions::ovals_of_cassini},
    {45, "f_paraboloid", 4, internal_functions::paraboloid},
    {46, "f_parabolic_torus", 6, internal_functions::parabolic_torus},
    {48, "f_pillow", 4, internal_functions::pillow},
    {49, "f_piriform", 4, internal_functions::piriform},
    {50, "f_piriform_2d", 10, internal_functions::piriform_2d},
    {54, "f_quartic_paraboloid", 4, internal_functions::quartic_paraboloid},
    {55, "f_quartic_saddle", 4, internal_functions::quartic_saddle},
    {56, "f_quartic_cylinder", 6, internal_functions::quartic_cylinder},
    {65, "f_steiners_roman", 4, internal_functions::steiners_roman},
    {66, "f_strophoid", 7, internal_functions::strophoid},
    {67, "f_strophoid_2d", 10, internal_functions::strophoid_2d},
    {71, "f_torus2", 6, internal_functions::torus2},
    {72, "f_torus_gumdrop", 4, internal_functions::torus_gumdrop},
    {73, "f_umbrella", 4, internal_functions::umbrella},
    {74, "f_witch_of_agnesi", 5, internal_functions::witch_of_agnesi},
    {75, "f_witch_of_agnesi_2d", 9, internal_functions::witch_of_agnesi_2d},
    // P0, P1, P2: the inverse scales of x, y, z; 1 on the ellipsoid.
    {17, "f_ellipsoid", 6,
     [](const double* a) {
       const double x = a[0] * a[3], y = a[1] * a[4], z = a[2] * a[5];
       return std::sqrt(x * x + y * y + z * z);
     }},
    // The polar angle from +y, in [0, π].
    {47, "f_ph", 3, [](const double* a) { return std::acos(a[1] / radius(a)); }},
    {57, "f_r", 3, [](const double* a) { return radius(a); }},
    // P0: the radius of the corners, P1…P3: the half-sizes; the signed distance outside,
    // less 10⁻⁶ (as POV-Ray's values are).
    {60, "f_rounded_box", 7,
     [](const double* a) {
       const double r = a[3];
       double sum = 0;
       for (int i = 0; i < 3; ++i) {
         const double d = std::max(std::abs(a[i]) - (a[4 + i] - r), 0.0);
         sum += d * d;
       }
       return std::sqrt(sum) - r - 1e-6;
     }},
    {61, "f_sphere", 4, [](const double* a) { return radius(a) - a[3]; }},
    // The azimuth atan2(x, z), in (−π, π].
    {69, "f_th", 3, [](const double* a) { return std::atan2(a[0], a[2]); }},
    // P0: the major radius (in the x-z plane), P1: the minor one.
    {70, "f_torus", 5,
     [](const double* a) {
       const double ring = std::sqrt(a[0] * a[0] + a[2] * a[2]) - a[3];
       return std::sqrt(ring * ring + a[1] * a[1]) - a[4];
     }},
    // Noise in [0, 1] (solidray's, not POV-Ray's lattice: the same character, not the same values).
    {76, "f_noise3d", 3, [](const double* a) { return noise(Vec3(a[0], a[1], a[2])); }},
    // P0 chooses POV-Ray's noise generator; solidray has one.
    {78, "f_noise_generator", 4, [](const double* a) { return noise(Vec3(a[0], a[1], a[2])); }},
};

}  // namespace

const InternalFunction* internal_function(int number) {
  for (const InternalFunction& f : table)
    if (f.number == number) return &f;
  return nullptr;
}

}  // namespace solidray
