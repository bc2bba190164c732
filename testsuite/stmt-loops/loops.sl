surface loops(float n = 4)
{
    float i, j, sum = 0;
    for (i = 0; i < n; i += 1)
        sum += i;
    while (sum > 1)
        sum /= 2;
    for (i = 0; i < 3; i += 1) {
        j = 0;
        while (j < 3) {
            j += 1;
            if (j == 2) continue;
            if (sum > 10) break;
            sum += j;
        }
    }
    Ci = sum;
}
