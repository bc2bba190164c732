light pspace(
    point from = point "shader" (0, 0, 0);
    point to = point "shader" (0, 0, 1);
    vector up = vector "world" (0, 1, 0);
    normal nn = normal "object" (0, 0, 1);
    point plain = point (1, 2, 3);
    point promoted = 2;)
{
    solar(to - from, 0)
        Cl = 1;
}
