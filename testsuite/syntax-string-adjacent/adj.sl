surface adj(string name = "tex" "ture" ".tx"; string two = "a"
    "b")
{
}
