// #ifndef defaults that -D NAME=VALUE overrides
#ifndef (R) #declare R = 1; #end
#ifndef (PX) #declare PX = 0; #end
sphere { <PX, 0, 0>, R }
