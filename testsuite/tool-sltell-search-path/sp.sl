surface sp(float Kd = 0.5) { Ci = Kd; }
