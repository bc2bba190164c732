/* Includes the patterns.h beside it, not Sheen's. */
#include "patterns.h"

surface ownsqr(output varying float c = 0)
{
    c = sqr(2);
}
