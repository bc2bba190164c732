light inferv(output float shadowed = 0; output color Cdiff = 0)
{
    illuminate(P) {
        shadowed = s;
        Cdiff = Cl;
        Cl = 1;
    }
}
