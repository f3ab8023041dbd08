// The program of the layer checks (core/CMakeLists.txt): it does nothing; linking it with every
// object of one layer and only the layers below is the check.
int main() { return 0; }
