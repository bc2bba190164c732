#pragma once
#pragma sheen something
#pragma
surface prag(float k = 1)
{
#pragma inside the body
    Ci = k;
}
