// the error is in the included file, on its line 3
#declare OK = 1;
#include "inc/bad.inc"
