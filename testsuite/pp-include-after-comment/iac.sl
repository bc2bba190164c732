/* header */ #include "k.h"
surface iac(float k = KK)
{
}
