surface broken(float Kd = ; color c = (1, 2)
{
    float x = 1 +* 2;
    if (x { Ci = 1; }
    for (;;) ;
    y = undeclared(x, "unterminated);
    Ci = color(1, 2, 3, 4) . N ^ "s";
    break 3;
    return 1;
}
}
