#declare F = function(a, precisionb }
#declare S = spline { linear_spline 0, <0, 0, 0>, 1, <1, 1, 1> }
#declare Ground = box { <-5, -1, -5> <5, 0, 5> }
#declare P = trace(Ground, <0, 5, 0>, -y, Normal) + S(0.5marble1, 2);
camera { fisline 0, <0, 0,<0, 1, -5> angle 360 look_at 0 }
sphere N+  { Pormal, 1 }
