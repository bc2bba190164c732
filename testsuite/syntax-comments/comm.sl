/* a block comment
   over several lines, with a * and a / inside */
// a line comment
surface /* between tokens */ comm(float a = 1 /* in a parameter list */ ; // trailing
    float b = 2 /* /* not nested */ ;
    string s = "/* not a comment */"; string t = "// nor this")
{
    // a line comment inside the body
    Ci = a;
    /**/ Oi = b; /***/
}
