surface v2u(float Kd = 1)
{
    uniform float a = s;
    uniform color c;
    c = Cs;
    uniform float ok = Kd * 2;
    Ci = a * c * ok;
}
