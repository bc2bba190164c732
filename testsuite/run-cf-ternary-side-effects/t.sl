/* ?: with side effects in both branches: only the taken one runs per point */
surface t(output varying float r = 0; output varying float a = 0; output varying float b = 0;
          output varying float n = 0)
{
    r = (u > 0.5) ? (a += 1) : (b += 10);
    r += (v < 0.5) ? (a = a * 3 + 2) : (b = b - 1);
    /* nested ternary, and one with function calls that count */
    float bump(output float k) { k += 1; return k; }
    n = (u < 0.25) ? bump(n) : ((u < 0.75) ? bump(n) + bump(n) : 0);
}
