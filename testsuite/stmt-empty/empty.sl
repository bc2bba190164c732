surface empty()
{
    ;
    ;;
    if (s > 0.5) ; else ;
    while (t > 2) ;
    { ; }
    Ci = 1;;
}
