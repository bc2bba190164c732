#include "lib.h"

surface mic(float k = LIBK)
{
    Ci = libfunc(k);
}
