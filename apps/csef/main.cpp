// The `csef` command-line tool: a thin face over the libraries (see csef/cli/commands.hpp).
#include <iostream>

#include "csef/cli/commands.hpp"
#include "csef/formats/hdf5_io.hpp"

int main(int argc, char** argv) {
  // Before any HDF5 use: a damaged input must end in csef's one line, not HDF5's shutdown
  // messages (see skip_hdf5_shutdown_at_exit).
  csef::formats::skip_hdf5_shutdown_at_exit();
  return csef::cli::run_main(argc, argv, std::cin, std::cout, std::cerr);
}
