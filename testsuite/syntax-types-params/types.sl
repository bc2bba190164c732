surface types(
    float f = 1.5;
    string str = "hello";
    color c = color (0.25, 0.5, 0.75);
    point p = point (1, 2, 3);
    vector v = vector (4, 5, 6);
    normal n = normal (0, 0, 1);
    matrix m = matrix (1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);)
{
    Ci = c * f;
}
