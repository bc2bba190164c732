#if 1
surface uif() { }
