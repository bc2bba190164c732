/* ctransform to and from hsv, hsl, xyz and YIQ, on known colours (one per point) */
surface t(output varying color src = 0, hsv = 0, hsl = 0, xyz = 0, yiq = 0, back = 0, ctor = 0)
{
    float k = floor(u * 7.5);
    color c = color(0.5, 0.5, 0.5);
    if (k == 0) c = color(1, 0, 0);
    if (k == 1) c = color(0, 1, 0);
    if (k == 2) c = color(0, 0, 1);
    if (k == 3) c = color(1, 1, 1);
    if (k == 4) c = color(0.2, 0.4, 0.6);
    if (k == 5) c = color(0.9, 0.7, 0.1);
    if (k == 6) c = color(0.3, 0.1, 0.25);
    src = c;
    hsv = ctransform("hsv", c);
    hsl = ctransform("rgb", "hsl", c);
    xyz = ctransform("XYZ", c);
    yiq = ctransform("YIQ", c);
    back = ctransform("hsv", "rgb", hsv) + ctransform("xyz", "rgb", xyz)
           + ctransform("YIQ", "rgb", yiq) - 2 * c;     /* = c */
    ctor = color "hsv" (comp(hsv, 0), comp(hsv, 1), comp(hsv, 2));   /* = c */
}
