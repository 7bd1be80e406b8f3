# csef::study: what an experiment is, callable from C++ and Python alike (docs/study.md): the
# experiment and scenario configs (typed, with the tool's one-line errors), the Table I
# experiment, the simulation campaigns (guidance, drilling, co-carrying), their statistics and
# tables, the trial and path logs, and the figures drawn from their data (tools/*.py).
# `csef experiment`, `plan`, `simulate` and Python's csef.study are faces of it. HDF5 (the
# logs, written through in-memory images) stays private.
csef_add_library(study
  SOURCES src/experiment_config.cpp src/plan_session.cpp src/path_output.cpp
          src/figure_script.cpp src/hdf5_image.cpp src/output_folder.cpp src/table1.cpp
          src/paired_comparison.cpp src/assessment.cpp src/assessment_files.cpp
  PUBLIC csef::motion csef::planner csef::metadata csef::config csef::baker csef::formats csef::fields
         csef::runtime
  PRIVATE ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
target_include_directories(csef_study SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
# The shipped tools/ (figure scripts) and configs/ are found in the source tree when not
# installed (figure_script.hpp).
target_compile_definitions(csef_study PRIVATE CSEF_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csef/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csef/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/recordings/ DESTINATION ${CMAKE_INSTALL_DATADIR}/csef/recordings)
# The simulation campaigns, when csef::sim is built (CSEF_HAVE_SIM tells the faces).
if(CSEF_BUILD_SIM)
  target_sources(csef_study PRIVATE src/sim_config_values.cpp src/sim_config.cpp
                                    src/cocarrying_config.cpp src/trial_log_file.cpp
                                    src/single_arm_study.cpp src/cocarrying_study.cpp
                                    src/simulation.cpp src/activation_table.cpp
                                    src/score_course_table.cpp src/sensitivity_study.cpp
                                    src/behaviour_table.cpp)
  target_link_libraries(csef_study PUBLIC csef::sim)
  target_compile_definitions(csef_study PUBLIC CSEF_HAVE_SIM=1)
else()
  # The simulation's headers are installed only with the library that implements them.
  install(CODE "foreach(_h simulation sim_config cocarrying_config)
    file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/csef/study/\${_h}.hpp\")
  endforeach()")
endif()
