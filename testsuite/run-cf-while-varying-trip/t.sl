/* a while loop whose trip count differs per point: loop until i > u*10 */
surface t(output varying float n = 0; output varying float sum = 0)
{
    float i = 0;
    while (i <= u * 10) {
        i += 1;
        sum += i * i;
    }
    n = i;
}
