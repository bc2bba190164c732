/* comp / setcomp of colours (varying index) and of matrices (varying row, column) */
surface t(output varying float c0 = 0, ci = 0, mc = 0; output varying color cs = 0;
          output varying matrix ms = 1)
{
    color c = color(u, 10 + v, 20 + u * v);
    c0 = comp(c, 0);
    float idx = floor(u * 2.99);                    /* 0, 1, 2 across the row */
    ci = comp(c, idx);
    cs = c;
    setcomp(cs, idx, -1);
    matrix m = matrix(0, 1, 2, 3,  4, 5, 6, 7,  8, 9, 10, 11,  12, 13, 14, 15);
    float row = floor(v * 3.99), col = floor(u * 3.99);
    mc = comp(m, row, col);
    setcomp(ms, col, row, u + v);
}
