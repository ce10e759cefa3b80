// found through the include path
#declare LIB_Z = 3;
#declare LibTex = texture { pigment { rgb <0.5, 0.25, 1> } finish { ambient 0.2 diffuse 0.5 } }
