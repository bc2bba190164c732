surface bad() { Ci = ; }
