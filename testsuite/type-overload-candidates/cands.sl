float weigh(float x) { return x; }
float weigh(color c; float k) { return k; }

surface cands()
{
    float a = smoothstep("lo", 1, 0.5);
    float b = weigh("str");
    float c = mix(1, "b", 0.5);
    Ci = a + b + c;
}
