float pick(float x) { return 1; }
float pick(color c) { return 2; }
float pick(point p) { return 3; }
float pick(string s) { return 4; }
color pick(float x) { return color (x, 0, 0); }

surface ovl()
{
    float a = pick(1);
    float b = pick(Cs);
    float c = pick(P);
    float d = pick("s");
    color e = pick(0.5);
    Ci = a + b + c + d + e;
}
