# csef::baker: turns a field definition into a sampled grid (grid layout, OpenMP, progress).
# No file formats. OpenMP stays private: nothing in the public headers needs it.
csef_add_library(baker
  SOURCES
    src/grid_spec.cpp
    src/progress.cpp
    src/parallel_nodes.cpp
    src/bake_tsef.cpp
    src/bake_tsef_switches.cpp
    src/bake_csef.cpp
    src/bake_region.cpp
    src/resolved_job.cpp
    src/bake_job.cpp
    src/baked_grid.cpp
  PUBLIC csef_fields csef_runtime
  PRIVATE OpenMP::OpenMP_CXX)
# Exact weighted distance transforms (docs/distance_transform.md).
target_sources(csef_baker PRIVATE
  src/distance_transform_1d.cpp
  src/distance_transform_passes.cpp
  src/distance_transform.cpp
  src/distance_transform_region.cpp)
