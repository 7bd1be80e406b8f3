# csef::motion: recorded motion in (BVH, OpenSim .mot/.sto), mapped to the 4-DoF upper limb's
# joint angles (docs/motion.md). Pure text parsing and geometry: Eigen and csef::fields; the
# regular-file check of csef::formats stays private.
csef_add_library(motion
  SOURCES src/model_joints.cpp src/bvh.cpp src/opensim_storage.cpp src/recording_file.cpp
  PUBLIC csef_fields csef_runtime
  PRIVATE csef::formats)
