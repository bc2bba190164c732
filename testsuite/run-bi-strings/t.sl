/* concat, format and printf with %f %d %s %c %p %m %e %g %%, match */
surface t(string name = "grid"; output varying float m1 = 0, m2 = 0, m3 = 0)
{
    uniform string s = concat(name, "-", "a", "b");   /* locals are varying by default */
    printf("uniform: %s %f %d %.2f %5.1f|%-4d|%%\n", s, 2.5, -2.9, PI, 1.25, 7);
    printf("c=%c p=%p\n", color(1, 0.5, 0.25), point(1, 2, 3));
    printf("m=%m\n", matrix(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16));
    printf("%.3p %e %g\n", normal(0, -1, 0.5), 1234.5, 0.0001);
    /* varying: one line per point, in point order */
    string who = (u > 0.5) ? "right" : "left";
    printf("%d %s %.3f\n", u * 4, who, v);
    string f = format("[%s:%d]", who, u * 10);
    m1 = match("]gr?id$", concat(f, name));
    m2 = match("^\\[right", f);
    m3 = match("l(e|i)ft:[0-9]+", f);
}
