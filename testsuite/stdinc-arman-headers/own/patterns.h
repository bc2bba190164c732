/* A shader's own patterns.h, found before Sheen's: its sqr cubes. */
float sqr(float x)
{
    return x * x * x;
}
