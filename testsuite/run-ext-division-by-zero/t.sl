/* the interpreter defines x / 0 = 0 (float, triple and mixed operands),
   so a division never makes an infinity or a NaN; mod(a, 0) = 0 too */
surface t(output varying float q = 0, qq = 0, md = 0, qa = 0; output varying color cq = 0;
          output varying vector vq = 0)
{
    float d = floor(u * 2) - 1;            /* -1, 0, 0, 1 over u = 0, 1/3, 2/3, 1 */
    q = (u + 1) / d;
    qq = 0 / (d * 0);                      /* 0 / 0 */
    md = mod(u * 3 + 1, d);
    cq = color(1, -2, u) / color(d, 1, d);
    vq = vector(u, 1, 2) / d;
    qa = 5;
    qa /= d;
}
