# csef::fields: the mathematics (kinematic models, regions, the analytic CSEF). No I/O,
# no threads, no grids (Result<T> comes from csef::runtime's header-only result.hpp).
csef_add_library(fields
  SOURCES
    src/region.cpp
    src/csef.cpp
    src/tsef_gradient.cpp
    src/tsef.cpp
    src/model_parameters.cpp
    src/model_registry.cpp
  PUBLIC Eigen3::Eigen csef::runtime)
# One folder per kinematic model (docs/extending.md): FK and Jacobian, IK branches, the
# TSEF over those branches, the paper's presets. Registered in src/model_registry.cpp.
target_sources(csef_fields PRIVATE
  src/models/planar2/planar_arm2.cpp
  src/models/planar2/ik_planar2.cpp
  src/models/planar2/tsef_planar2.cpp
  src/models/planar2/presets.cpp
  src/models/upper_limb4/upper_limb4.cpp
  src/models/upper_limb4/ik_swivel.cpp
  src/models/upper_limb4/tsef_upper_limb4.cpp
  src/models/upper_limb4/presets.cpp)
# RULA assessor and its differentiable surrogate.
target_sources(csef_fields PRIVATE
  src/rula_tables.cpp
  src/rula_bands.cpp
  src/rula_options.cpp
  src/rula_angles.cpp
  src/rula_score.cpp
  src/rula_surrogate.cpp
  src/rula_optimum.cpp)
