/* nested functions: output formals passed down two levels, extern variables
   of the enclosing scopes read and written */
surface t(float gain = 3; output varying float r = 0; output varying float o = 0; output varying float cnt = 0)
{
    float acc = 0;
    void inner(float x; output float res) {
        extern float gain;
        extern float acc;
        res = x * gain;
        acc += 1;
    }
    float outer(float x; output float res2) {
        extern float acc;
        float tmp;
        inner(x, tmp);          /* output formal of outer's local */
        inner(tmp, res2);       /* output formal forwarded from outer's own output */
        if (x > 0.5)
            acc += 10;
        return tmp + 1;
    }
    r = outer(u + v, o);
    cnt = acc;
}
