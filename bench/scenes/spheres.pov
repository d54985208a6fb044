// Benchmark: 1,000 spheres on a plane, two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 12, -28> look_at <0, 0, 4> right x * image_width / image_height angle 50 }
light_source { <-30, 40, -30> color rgb <1, 0.95, 0.9> }
light_source { <30, 25, -20> color rgb <0.35, 0.4, 0.5> }
background { color rgb <0.3, 0.4, 0.6> }
// Scattered by fractional parts of multiples of irrational numbers (a low-discrepancy set).
#for (I, 0, 999)
  sphere {
    <-20 + 40 * mod(I * 0.6180339887, 1), 0.4 + 2 * mod(I * 0.7548776662, 1), -10 + 40 * mod(I * 0.5698402910, 1)>,
    0.3 + 0.5 * mod(I * 0.8191725134, 1)
    pigment { color rgb <mod(I * 0.41, 1), mod(I * 0.73, 1), mod(I * 0.29, 1)> }
    finish { phong 0.6 specular 0.2 }
  }
#end
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 scale 2 } }
