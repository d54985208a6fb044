// reference: povray 160x120
// A camera normal on a camera turned by look_at: POV-Ray tilts the rays in scene
// coordinates, not in the camera's frame. A waves normal (POV-Ray's measured wave sources)
// and checkered walls that show every ray's tilt.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <3, 2, -5> look_at <0, 0.5, 0> right x * 4/3 up y angle 60
  normal { waves 0.25 frequency 8 phase 0.3 } }
plane { -z, -3 pigment { checker rgb 1 rgb 0.1 scale 0.25 } finish { ambient 1 diffuse 0 } }
plane { x, -6 pigment { checker rgb <1, 0.2, 0.1> rgb 0.1 scale 0.25 } finish { ambient 1 diffuse 0 } }
plane { y, -2 pigment { checker rgb <0.2, 0.4, 1> rgb 0.1 scale 0.25 } finish { ambient 1 diffuse 0 } }
