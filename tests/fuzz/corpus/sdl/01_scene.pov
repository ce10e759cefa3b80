#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.2, 0.2, 0.2> max_trace_level 6 }
#declare R = 0.75;
#declare Glass = texture { pigment { rgbf <0.9, 0.9, 1, 0.8> } finish { specular 0.6 roughness 0.02 reflection 0.1 } }
#macro Ball(P, S) sphere { P, S texture { pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.5 phong_size 30 } } } #end
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 8, -4>, color rgb <1, 1, 1> }
light_source { <4, 3, -6>, rgb 0.4 }
background { color rgb <0.1, 0.2, 0.3> }
plane { y, -1 pigment { color rgb 0.8 } finish { reflection 0.2 } }
Ball(<-2, 0, 0>, R)
box { <-0.5, -1, -0.5>, <0.5, 0, 0.5> rotate <0, 30, 0> translate <2, 0, 0> pigment { rgb <0.2, 0.8, 0.3> } }
cylinder { <0, -1, 2>, <0, 1, 2>, 0.4 open pigment { rgb 1 } }
cone { <1, -1, 3>, 0.6, <1, 1, 3>, 0.1 pigment { rgb <1, 1, 0> } }
torus { 1, 0.25 rotate x*90 translate <0, 1, 1> pigment { rgb <0, 0, 1> } }
disc { <0, 2, 4>, <0, 0, -1>, 1 pigment { rgb 0.5 } no_shadow }
#if (R > 0.5)
difference {
  sphere { <0, 0.5, 0>, 1 }
  box { <-2, 0.5, -2>, <2, 2, 2> }
  texture { Glass }
  interior { ior 1.5 }
}
#else
sphere { 0, 1 }
#end
intersection { sphere { <0, 0, 0>, 1 } sphere { <0.5, 0, 0>, 1 inverse } translate <-1, 2, 2> pigment { rgb 1 } }
merge { sphere { <0, 0, 0>, 0.5 } sphere { <0.5, 0, 0>, 0.5 } translate <1, 2, 0> pigment { rgb <1, 0, 1> } }
union { sphere { <0, 0, 0>, 0.2 } box { -0.1, 0.1 } scale 2 matrix <1,0,0, 0,1,0, 0,0,1, 0,3,0> pigment { rgb 1 } }
