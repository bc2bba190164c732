void setit(output float x)
{
    x = 1;
}

surface ro(float Kd = 1; output float Ko = 0)
{
    Kd = 2;
    Ko = 3;
    setit(Kd);
    setit(Ko);
    Ci = Kd;
}
