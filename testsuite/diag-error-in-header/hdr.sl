#include "helpers.h"

surface hdr()
{
    Ci = brighten(Cs);
}
