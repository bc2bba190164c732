/* spline with 40 knots in the list form (42 operands with the result and
   the value): operands past the 32nd were once taken for written ones, and
   a varying value then made a knot constant "vary" (a compile error). */
surface t(output varying float cr = 0, li = 0)
{
    float x = u;
    cr = spline(x, 3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8, 9, 7, 9, 3, 2, 3, 8, 4,
                   6, 2, 6, 4, 3, 3, 8, 3, 2, 7, 9, 5, 0, 2, 8, 8, 4, 1, 9, 7);
    li = spline("linear", x, 3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8, 9, 7, 9, 3, 2, 3, 8, 4,
                   6, 2, 6, 4, 3, 3, 8, 3, 2, 7, 9, 5, 0, 2, 8, 8, 4, 1, 9, 7);
}
