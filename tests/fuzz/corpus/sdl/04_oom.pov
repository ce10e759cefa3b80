…#declare M = 1;
sphere { <0,0,0>, 1 pigment { rgb 1 } }
sphere { <1,0,0>, 1 pigment { rgb 1 } }
sphere { <2,0,0>, 1 pigment { rgb 1 } }
union { sphere { 0, 1 } sphere { x, 1 } }
