// Compiled with csef::formats only (no HDF5 include path): fails to build if a public
// formats header includes an HDF5 header.
#include "csef/formats/checksum.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/schema.hpp"

#ifdef H5_VERS_MAJOR
#error "an HDF5 header leaked into the public csef/formats headers"
#endif
