/* return inside a varying if: the returning points stop, the rest of the
   function (including its side effects on an output formal) runs only for the others */
float f(float x; output float calls)
{
    calls += 1;
    if (x > 0.5)
        return 100 + x;
    calls += 10;
    float y = x * 2;
    if (x < 0.2) {
        return -1;
    }
    calls += 100;
    return y;
}
surface t(output varying float r = 0; output varying float c = 0)
{
    r = f(u, c);
    r += f(1 - v, c);
}
