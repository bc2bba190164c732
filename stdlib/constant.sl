/* constant: a flat surface in the primitive's own colour and opacity,
 * unaffected by any light. */
surface
constant()
{
    Oi = Os;
    Ci = Os * Cs;
}
