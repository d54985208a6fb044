// reference: povray 240x180
// Layered textures (issue 6): several texture { } blocks on one object, each on top of the
// one before, composited by the filter and transmit of the layers above; declared layered
// textures; a layered texture of woods.inc. The layers share one finish (no highlights), the
// case where solidray composites exactly as POV-Ray lights layer by layer.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "woods.inc"

camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.1, 0.15, 0.3> }

// An opaque checker under a gradient that fades from clear to a red tint (filter) and to
// white (transmit).
plane { y, 0
  texture { pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.2, 0.3, 0.4> } }
  texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbf <1, 0.2, 0.2, 0.7>] [1 rgbt <1, 1, 1, 0.3>] }
                      scale 3 } }
}
#declare Spots = texture { pigment { rgb <0.2, 0.4, 0.9> } }
  texture { pigment { leopard color_map { [0 rgbt 1] [0.3 rgbt 1] [0.4 rgb <1, 0.9, 0.2>] [1 rgb <1, 0.6, 0.1>] } scale 0.12 } }
  texture { pigment { gradient y color_map { [0 rgbt <0, 0, 0, 1>] [0.5 rgbt <0, 0, 0, 0.6>] [1 rgbt <0, 0, 0, 1>] } scale 0.5 } };
sphere { <-2, 1, 0>, 1 texture { Spots } }
sphere { <0.3, 1, 1>, 1 texture { T_Wood3 } scale 1 }
box { <1.6, 0, -1>, <3.2, 1.6, 0.6>
  texture { pigment { rgb <0.3, 0.6, 0.3> } }
  texture { pigment { hexagon rgbt 1, rgbf <1, 1, 0, 0.5>, rgb <0.6, 0.1, 0.1> scale 0.25 } }
  rotate y * 20 }
