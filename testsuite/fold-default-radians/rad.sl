surface rad(float coneangle = radians(30); float deg = degrees(PI); float twopi = 2*PI)
{
}
