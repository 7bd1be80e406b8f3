# csef::motion: the mapping to the model's joints and the recording readers.
csef_add_test(motion_tests
  SOURCES test_model_joints.cpp test_bvh.cpp test_opensim_storage.cpp
  LIBS csef::motion csef_test_support)
