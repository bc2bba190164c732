/* min max clamp mix step smoothstep, float and color, on varying inputs */
surface t(output varying float mn = 0, mx = 0, mn3 = 0, cl = 0, mi = 0, st = 0, ss = 0;
          output varying color cmn = 0, cmx = 0, ccl = 0, cmi = 0)
{
    float x = 4 * u - 2;
    float y = 2 * v - 1;
    mn = min(x, y);
    mx = max(x, y);
    mn3 = min(x, y, 0.5 - u);
    cl = clamp(x, -0.5, 1.25);
    mi = mix(x, y, u);
    st = step(y, x);
    ss = smoothstep(-1, 1.5, x);
    color a = color(x, y, u), b = color(y, 0.25, -x);
    cmn = min(a, b);
    cmx = max(a, b);
    ccl = clamp(a, color(-1, 0, 0.25), color(1, 0.5, 0.75));
    cmi = mix(a, b, v);
}
