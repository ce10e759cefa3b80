// included from nested.pov
#declare A_X = 1;
#include "b.inc"
