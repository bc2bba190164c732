surface poly(string map = "m.tx")
{
    color cn = noise(P);
    float fn = noise(P);
    point pn = noise(s, t);
    vector vn = vector noise(P, 0.5);
    color cc = color cellnoise(P);
    float ft = texture(map);
    color ct = texture(map, s, t);
    float f2 = float texture(map[1], s, t, "blur", 0.1);
    color c2 = color texture(map);
    float r = random();
    color cr = color random();
    Ci = cn * fn + ct * ft + c2 * f2 + cc + cr * r + color (xcomp(pn), ycomp(vn), 0);
}
