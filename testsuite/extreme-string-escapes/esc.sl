surface esc(string s = "nl\n tab\t bs\\ dq\" bel\a bsp\b ff\f vt\v cr\r q\? sq\' oct\101 hex\x41 end"; string oct = "\0612\063"; string empty = "")
{
}
