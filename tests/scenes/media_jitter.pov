// Media sampling with jitter, for the 1-vs-2-threads test (render.same_bytes_for_1_and_2_threads_media):
// jittered samples in a scattering beam, an emitting ball with a density pattern and
// jittered atmospheric media. The jitter comes from a hash of each ray, so the picture
// does not depend on the thread count.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 1.2, 0> angle 50 }
media { scattering { 1, 0.01 } samples 3 jitter 1 }
light_source { <-1.5, 6, 0> rgb 1.5 spotlight point_at <-1.5, 0, 0> radius 10 falloff 16 }
plane { y, 0 hollow pigment { rgb 0.7 } }
sphere { <-1.4, 3.2, 0>, 0.35 pigment { rgb <1, 0.3, 0.2> } }
box { <-3.5, 0.01, -1.5>, <0.4, 5.5, 1.5> pigment { rgbt 1 } hollow
  interior { media { scattering { 5, 0.3 eccentricity 0.3 } samples 6 jitter 0.8 } } }
sphere { <2, 1.5, 0>, 1 pigment { rgbt 1 } hollow
  interior { media { emission 1 absorption 0.5 jitter 1 samples 4 density { bozo color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } } } } }
