#include "entropy.h"

surface mi()
{
    Ci = 1;
}
