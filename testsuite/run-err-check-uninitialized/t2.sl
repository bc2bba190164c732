/* every point assigns x before reading it: nothing to report */
surface t2(output varying float r = 0)
{
    float x;
    if (u > 0.5)
        x = 1;
    else
        x = 2;
    r = x + 1;
}
