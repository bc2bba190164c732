surface oo(float Kd = 1) { Ci = Kd; }
