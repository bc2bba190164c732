/* three levels of nested varying ifs; each leaf gets its own code */
surface t(output varying float r = 0)
{
    if (u > 0.4) {
        if (v > 0.4) {
            if (u + v > 1.6)
                r = 1;
            else
                r = 2;
        } else {
            r = 3;
            if (u > 0.9)
                r += 10;
        }
    } else {
        if (v < 0.1)
            r = 4;
        else {
            if (u == 0)
                r = 5;
            r += 100;
        }
    }
}
