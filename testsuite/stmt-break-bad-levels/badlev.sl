surface badlev()
{
    float i, j;
    break;
    for (i = 0; i < 2; i += 1) {
        for (j = 0; j < 2; j += 1) {
            break 3;
            continue 0;
            break 1.5;
        }
    }
    continue;
}
