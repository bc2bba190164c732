#define STEP 0.5
#define SQR(x) ((x) * (x))
#if defined(STEP) && STEP > 0
volume fog2(float distance = 1; color background = 0; float steps = 8)
{
    float d = 1 - exp(-length(I) / distance);
    uniform float k;
    for (k = 0; k < steps; k += STEP) d = d * 0.99;
    Ci = mix(Ci, background, SQR(d));
    Oi = mix(Oi, color(1, 1, 1), d);
}
#else
imager never() { Ci = 0; }
#endif
