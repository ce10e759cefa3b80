// nested includes: inc/a.inc includes b.inc (found beside a.inc), which
// includes lib.inc (found only on the include path tests/data/sdl/lib)
#version 3.7;
#include "inc/a.inc"
sphere { <A_X, B_Y, LIB_Z>, 1 texture { LibTex } }
