surface fbm(
    float a = clamp(5, 0, 1);
    float b = max(1, 7, 3);
    float c = sign(-2);
    float d = smoothstep(0, 1, 0.5);
    float e = mix(0, 10, 0.25);
    float f = step(0.5, 1);
    string g = concat("ab", "cd", "ef");
    color h = mix(color (0, 0, 0), color (1, 1, 1), 0.5);)
{
}
