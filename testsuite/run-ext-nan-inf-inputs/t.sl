/* NaN and infinities (made by overflow: (1e38 + u) * 10 = inf, inf - inf = NaN)
   through the math functions, per docs/numerics/math.md */
surface t(output varying float inf = 0, nan = 0, r1 = 0, r2 = 0, r3 = 0, r4 = 0, r5 = 0, r6 = 0, r7 = 0,
          r8 = 0, r9 = 0, r10 = 0, r11 = 0, r12 = 0, r13 = 0, r14 = 0, r15 = 0, r16 = 0)
{
    inf = (1e38 + u) * 10;
    nan = inf - inf;
    r1 = exp(inf * (u - 0.5) * 2);     /* exp(-inf), exp(inf): 0, inf (u = 0.5: exp(NaN)) */
    r2 = atan(-inf);                   /* -pi/2 */
    r3 = sqrt(inf);                    /* inf */
    r4 = inversesqrt(inf);             /* 0 */
    r5 = log(inf);                     /* inf */
    r6 = abs(-inf);                    /* inf */
    r7 = sign(nan);                    /* NaN */
    r8 = floor(inf);                   /* inf */
    r9 = clamp(inf, 0, 1);             /* 1 */
    r10 = clamp(nan, 0, 1);            /* NaN */
    r11 = max(-inf, 1);                /* 1 */
    r12 = min(1, nan);                 /* NaN, either order */
    r13 = mix(1, inf, 0);              /* inf * 0: NaN */
    r14 = mod(inf, 2);                 /* NaN */
    r15 = sin(inf);                    /* NaN */
    r16 = pow(2, -inf);                /* 0 */
}
