#define K 0.5
#define F(x) (x * K)
/* comment */
surface pe(float k = F(2)) // trailing
{
    Ci = K;
}
