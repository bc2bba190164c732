surface levels()
{
    float i, j, k, sum = 0;
    for (i = 0; i < 4; i += 1) {
        for (j = 0; j < 4; j += 1) {
            if (j > i) continue 2;
            for (k = 0; k < 4; k += 1) {
                if (k > j) break 2;
                if (k == 3) break 3;
                sum += 1;
            }
        }
    }
    Ci = sum;
}
