// Placeholder: the benchmark driver.
int main() { return 0; }
