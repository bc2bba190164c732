#include "self.h"
float f(float x) { return x; }
