// Loops, break and continue with levels, ternaries and compound assignment.
surface loops(float n = 4; uniform float limit = 10)
{
    float i, j, sum = 0;
    for (i = 0; i < n; i += 1) {
        j = 0;
        while (j < i) {
            j += 1;
            if (j == 2) continue;
            if (sum > limit) break 2;
            sum += (i > j) ? i - j : j - i;
        }
    }
    varying float k = 0;
    while (k < s * 10) k += 1;
    Ci = color(sum / (limit + 1), k / 10, mod(sum, 3) / 3);
    Oi = 1;
}
