surface misplaced()
{
    illuminate(P)
        Ci = 1;
    solar()
        Ci = 2;
    illuminance(P) {
        illuminance(P)
            Ci += Cl;
    }
}
