#define SCALE(x) ((x) * undefinedscale)
#define TWICE(x) \
    ((x) + (x) + \
     nosuchname)

surface mac()
{
    float a = SCALE(2);
    float b = TWICE(a);
    Ci = a + b;
}
