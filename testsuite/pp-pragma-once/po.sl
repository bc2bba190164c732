#include "once.h"
#include "once.h"
surface po(float k = ONCE)
{
    Ci = f(k);
}
