/* A value returned through two levels of function calls is a chain of
 * copies, op -> $t2 -> $t1 -> a, and is read only inside a varying if.
 * Copy propagation once wrote the op through the first copy and then the
 * second copy (already removed) through the third, and lost `a`: Ci was 0
 * at every point (found in BMRT's oakplank.sl). */
float f(float x) { return x * 2; }
float g(float x) { float y = f(x); return y; }
surface nested()
{
    float a = g(s);
    Ci = 0;
    if (t > 0.3)
        Ci = a;
}
