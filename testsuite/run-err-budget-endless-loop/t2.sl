/* the same with a for loop whose step never reaches the bound */
surface t2(output varying float r = 0)
{
    float i;
    for (i = 0; i < 10; i += 0)
        r += 1;
}
