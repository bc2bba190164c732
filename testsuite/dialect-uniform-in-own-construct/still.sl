/* What still differs between points is still made varying: a counter
   declared outside a loop that some points leave early, a local given the
   result of a function whose returns differ between points, and one
   declared in a varying if but assigned in a deeper one. */
float pick() { if (s > 0.5) return 1; return 2; }
surface still(uniform float rad = 2; output varying float a = 0, b = 0, c = 0)
{
    uniform float n = 0, i;
    for (i = 0; i < 3; i += 1) {
        if (t > 0.5) break;
        n = n + rad;
    }
    a = n;
    if (u > 0.25) {
        uniform float k = pick() * rad;
        b = k;
    }
    if (u > 0.25) {
        uniform float m = rad;
        if (v > 0.5) m = rad * 3;
        c = m;
    }
}
