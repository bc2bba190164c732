/* an assignment inside a varying loop condition runs only for the points still
   looping; a varying-trip for loop under a varying if; continue 2 from a while
   inside a for, so the code after the while is never reached */
surface t(output varying float a = 0, b = 0, c = 0, d = 0)
{
    float i = 0;
    while ((i += 1) < u * 5)
        a += 1;
    b = i;
    float j;
    if (u > 0.5) {
        for (j = 0; j < u * 4; j += 1) {
            c += j;
        }
    }
    float k = 0;
    for (i = 0; i < 3; i += 1) {
        k = 0;
        while (k < 5) {
            k += 1;
            if (k > u * 4) continue 2;
            d += 1;
        }
        d += 100;
    }
}
