/* colour-space extremes: grey and black in hsv/hsl (hue 0, saturation 0),
   hue outside [0, 1) wraps, xyY of black is the D65 chromaticity, names are
   case-insensitive, an unknown name is an error and leaves the colour unchanged */
surface t(output varying color g = 0, bk = 0, gl = 0, wr = 0, xy = 0, ci = 0, un = 0)
{
    g = ctransform("hsv", color(u, u, u));              /* (0, 0, u) */
    bk = ctransform("hsv", color(0, 0, 0));
    gl = ctransform("hsl", color(u, u, u));             /* (0, 0, u) */
    wr = ctransform("hsv", "rgb", color(1 + u / 3, 1, 1)) - ctransform("hsv", "rgb", color(u / 3, 1, 1));
    xy = ctransform("xyY", color(0, 0, 0));
    ci = ctransform("HSV", color(1, 0, 0)) - ctransform("hsv", color(1, 0, 0));
    un = ctransform("nosuchspace", color(u, 2, 3));
}
