#include <lib.h>
#include "sub/other.h"

surface inca(float k = LIBK; float j = OTHERJ)
{
    Ci = k + j;
}
