#declare A = 1;
#ifdef (A) sphere { <0,0,A>, 1 pigment { rgb 1 } } #end
#undef A
#ifndef (A) light_source { <0,5,0>, rgb 1 } #end
#include "sdl_include.inc"
object { Inc_Obj translate x }
