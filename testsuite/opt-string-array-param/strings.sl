surface strings(string name = "a\tb\"c\\d\101\x42"; string list[2] = {"x", "y"})
{
    string s2 = concat(name, "-", list[0]);
    printf("%s %f %c %p\n", s2, s, Cs, P);
    string f = format("%d:%s", 3, shadername());
    float hit = match("^a.*", s2);
    uniform float res[2];
    option("Format", res);
    attribute("identifier:name", f);
    Ci = hit * color "rgb" (1, 0, 0) + color(res[0] / 640);
    Oi = 1;
}
