light illinlight()
{
    illuminance(P)
        Cl = 1;
    illuminate(P) {
        solar()
            Cl = 1;
    }
}
