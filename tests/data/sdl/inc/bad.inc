// included from bad_inc.pov
#declare Fine = 2;
sphere { 0, 1 pigment { bozo } }
