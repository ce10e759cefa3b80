// includes itself forever: must stop at the nesting limit
#include "self.pov"
