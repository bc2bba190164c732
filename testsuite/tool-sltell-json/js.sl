surface js(float Kd = 0.5; string map = "a\"b"; color tint = color (1, 0.5, 0.25); output varying float aov = 0; float arr[2] = {1, 2})
{
    aov = s;
    Ci = Kd * tint;
}
