#include "late.h"
surface late(output varying float o = 0) { o = LATE; }
