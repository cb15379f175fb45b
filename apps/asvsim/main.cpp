#include <cstdio>
#include "asvsim/version.hpp"
int main() { std::printf("asvsim %s\n", asvsim::versionString()); }
