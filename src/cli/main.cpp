// SPDX-License-Identifier: MIT
// placeholder, replaced by the CLI
#include "seacable/build_info.hpp"
#include <iostream>
int main() { std::cout << seacable::version() << "\n"; }
