/* A shader's own MINFILTWIDTH, defined before the header, is kept. */
#define MINFILTWIDTH 0.25
#include "filterwidth.h"

surface minwidth(output varying float fwc = 0)
{
    fwc = filterwidth(7);
}
