surface tern(
    float a = 1 < 2 ? 10 : 20;
    float b = 0 > 1 ? 1 : 0 > 1 ? 2 : 3;
    float c = 1 < 2 ? 0 > 1 ? 4 : 5 : 6;
    float d = (1 < 2 && 2 < 1) || !(3 < 2) ? 7 : 8;
    string e = "x" == "x" ? "same" : "differ";
    float f = color (1, 2, 3) != color (1, 2, 3) ? 1 : 0;)
{
}
