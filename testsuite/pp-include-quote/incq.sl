#include "consts.h"

surface incq(float k = KVALUE)
{
    Ci = sqr(k);
}
