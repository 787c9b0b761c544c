// Placeholder entry replaced by the real CLI in this same change set.
int main() { return 0; }
