/* helpers with a mistake */
color brighten(color c)
{
    return c * factor;
}
