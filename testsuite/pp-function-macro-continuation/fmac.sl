#define SQR(x) ((x) * (x))
#define LERP(a, b, t) \
    ((a) * (1 - (t)) + \
     (b) * (t))
#define EMPTY()

surface fmac(float a = SQR(3); float b = LERP(10, 20, 0.5); float c = SQR(1 + 1) EMPTY())
{
    float x = LERP(s, t, SQR(u));
    Ci = x;
}
