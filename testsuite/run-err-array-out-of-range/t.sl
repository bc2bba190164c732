/* array index out of range at some points: an error with the line, the
   faulty read gives 0, the other points are intact */
surface t(output varying float r = 0; output varying float q = 0)
{
    float arr[3] = {10, 20, 30};
    q = 5;
    r = arr[u * 4];
    q = 6;
    arr[1] = u;
    q += arr[1] + arr[floor(v * 2.5)];
}
