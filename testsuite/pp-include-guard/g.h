#ifndef G_H
#define G_H
#define GVAL 1.5
float twice(float x) { return 2 * x; }
#endif
