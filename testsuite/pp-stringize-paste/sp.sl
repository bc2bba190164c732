#define STR(x) #x
#define XSTR(x) STR(x)
#define CAT(a, b) a ## b
#define VERSION 42

surface sp(string name = STR(hello world); string ver = XSTR(VERSION); float CAT(Kd, _scaled) = 2; float CAT(k, 1) = CAT(1, 5))
{
    Ci = Kd_scaled * k1;
}
