surface twice(output varying float o = 0) { o = 1; }
