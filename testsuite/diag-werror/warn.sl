light warn(output float shadowed = 0)
{
    illuminate(P) {
        shadowed = s;
        Cl = 1;
    }
}
