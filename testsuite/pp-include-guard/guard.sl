#include "g.h"
#include "g.h"
surface guard(float k = GVAL)
{
    Ci = twice(k);
}
