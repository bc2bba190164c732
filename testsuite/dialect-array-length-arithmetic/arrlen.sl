/* An array length written as arithmetic on numbers, as C allows and as a
   macro often leaves it: the initializers' sizes check the lengths. */
#define NLIGHTS 2
surface arrlen(float w[(1+1+1)] = {1, 2, 3}; output varying float sum = 0)
{
    float k[NLIGHTS * 2] = {10, 20, 30, 40};
    float h[9 / 2] = {100, 200, 300, 400};  /* 4.5: the whole part, as a number length */
    uniform float i;
    for (i = 0; i < 3; i += 1) sum += w[i];
    for (i = 0; i < 4; i += 1) sum += k[i] + h[i];
}
