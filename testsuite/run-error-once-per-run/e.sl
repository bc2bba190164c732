surface e() {
    float i;
    point p = 0;
    for (i = 0; i < 5; i += 1)
        p += transform("nowhere", P);
    Ci = color(p);
}
