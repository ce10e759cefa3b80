// included from inc/a.inc; found beside it
#declare B_Y = 2;
#include "lib.inc"
