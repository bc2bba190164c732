/* A constant colour for the sphere. */
surface constant(color c = color(0.9, 0.2, 0.1)) { Ci = c; Oi = 1; }
