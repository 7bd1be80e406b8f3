// Compiled with csef::formats only: fails to build if the public OctoMap API header pulls in
// an OctoMap header (OctoMap must stay private to csef::formats).
#include "csef/formats/octomap_io.hpp"

#if defined(OCTOMAP_TYPES_H) || defined(OCTOMAP_ABSTRACT_OCTREE_H)
#error "an OctoMap header leaked into csef/formats/octomap_io.hpp"
#endif
