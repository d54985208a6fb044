#pragma once
// The internal functions of functions.inc, by family, for the table in
// internal_functions.cpp. Each takes (x, y, z, P0, P1, …) and gives POV-Ray 3.7's value.

namespace solidray::internal_functions {

struct Point2 {
  double u, v;
};

// The (u, v) point at which a "_2d" curve is evaluated, from (x, y, z) = a[0..2] and the
// SOR switch, offset and angle (internal_functions_algebraic.cpp).
Point2 sweep_2d(const double* a, double sor, double offset, double angle);

// internal_functions_algebraic.cpp
double algbr_cyl1(const double* a);
double algbr_cyl2(const double* a);
double algbr_cyl3(const double* a);
double algbr_cyl4(const double* a);
double bicorn(const double* a);
double bifolia(const double* a);
double boy_surface(const double* a);
double crossed_trough(const double* a);
double cubic_saddle(const double* a);
double cushion(const double* a);
double devils_curve(const double* a);
double dupin_cyclid(const double* a);
double devils_curve_2d(const double* a);
double enneper(const double* a);
double folium_surface(const double* a);
double folium_surface_2d(const double* a);
double glob(const double* a);
double heart(const double* a);
double hunt_surface(const double* a);
double hyperbolic_torus(const double* a);
double kampyle_of_eudoxus(const double* a);
double kampyle_of_eudoxus_2d(const double* a);
double klein_bottle(const double* a);
double kummer_surface_v1(const double* a);
double kummer_surface_v2(const double* a);
double lemniscate_of_gerono(const double* a);
double lemniscate_of_gerono_2d(const double* a);
double mitre(const double* a);
double nodal_cubic(const double* a);
double ovals_of_cassini(const double* a);
double paraboloid(const double* a);
double parabolic_torus(const double* a);
double pillow(const double* a);
double piriform(const double* a);
double piriform_2d(const double* a);
double quartic_paraboloid(const double* a);
double quartic_saddle(const double* a);
double quartic_cylinder(const double* a);
double steiners_roman(const double* a);
double strophoid(const double* a);
double strophoid_2d(const double* a);
double torus2(const double* a);
double torus_gumdrop(const double* a);
double umbrella(const double* a);
double witch_of_agnesi(const double* a);
double witch_of_agnesi_2d(const double* a);

// internal_functions_fields.cpp
double blob(const double* a);
double blob2(const double* a);
double cross_ellipsoids(const double* a);
double flange_cover(const double* a);
double isect_ellipsoids(const double* a);
double spikes(const double* a);

// internal_functions_helix.cpp
double helical_torus(const double* a);
double helix1(const double* a);
double helix2(const double* a);
double spiral(const double* a);

// internal_functions_noise.cpp
double hetero_mf(const double* a);
double ridge(const double* a);
double ridged_mf(const double* a);

// internal_functions_shapes.cpp
double comma(const double* a);
double hex_x(const double* a);
double hex_y(const double* a);
double mesh1(const double* a);
double poly4(const double* a);
double polytubes(const double* a);
double quantum(const double* a);
double spikes_2d(const double* a);
double superellipsoid(const double* a);

}  // namespace solidray::internal_functions
