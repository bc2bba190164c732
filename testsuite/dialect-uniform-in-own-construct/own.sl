/* A uniform local declared inside a construct that runs under varying
   control (a varying if's body, a function called there, a loop body after
   a varying break) and given a uniform value there stays uniform, with no
   warning: it lives only while the construct runs, so every point the
   construct runs for sees the one value. Advanced RenderMan's
   reflections.h does this (uniform float r2 = envrad * envrad). */
float scaled(uniform float rad; float x)
{
    uniform float r2 = rad * rad;
    return r2 * x;
}
surface own(uniform float rad = 2; output varying float a = 0, b = 0, c = 0)
{
    if (s > 0.5)
        a = scaled(rad, t);
    if (s > 0.5) {
        uniform float r3 = rad * rad * rad;
        b = r3;
    }
    float i;  /* varying: the loop is varying too */
    for (i = 0; i < 2; i += 1) {
        if (t > 0.5) break;
        uniform float q = rad * 5;
        c += q;
    }
}
