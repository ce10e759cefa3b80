#declare Inc_Obj = sphere { 0, 0.5 pigment { rgb <0.5, 0.5, 1> } }
