// The `csef` command-line tool: a thin face over the libraries (see csef/cli/commands.hpp).
#include <iostream>

#include "csef/cli/commands.hpp"

int main(int argc, char** argv) {
  return csef::cli::run_main(argc, argv, std::cin, std::cout, std::cerr);
}
