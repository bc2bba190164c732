/* if/else where the points split: both branches run, each under its own mask */
surface t(output varying float r = 0; output varying float q = 0; output varying float w = 5)
{
    if (u > 0.5)
        r = 1;
    else
        r = 2;
    if (u < 0.3 || v > 0.6) {
        q = u + v;
    } else if (u + v > 1) {
        q = -1;
    } else {
        q = 10;
    }
    /* only some points assign: the others keep the default */
    if (v == 0.5 && u != 0.5)
        w = u * 100;
}
