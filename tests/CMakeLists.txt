include(GoogleTest)
add_executable(antenna_tests
  antenna_model_test.cc
  appendix_test.cc
  cantilever_test.cc
  design_test.cc
  drivers_reliability_test.cc
  eigen_analysis_test.cc
  fast_simulator_test.cc
  fe_job_test.cc
  fe_model_test.cc
  errata_effects_test.cc
  controller_test.cc
  controller_structure_test.cc
  smoothed_abscissa_test.cc
  state_space_test.cc
  output_feedback_test.cc
  dynamic_structure_test.cc
  fe_design_test.cc
  formulation_test.cc
  golden_test.cc
  job_layer_test.cc
  job_layer_reliability_test.cc
  job_layer_round4_test.cc
  layering_test.cc
  linearization_test.cc
  nlp_solver_test.cc
  option_schema_test.cc
  mast_identification_test.cc
  messages_test.cc
  problem_test.cc
  reproduce_test.cc
  robust_test.cc
  rounding_test.cc
  robust_design_test.cc
  slew_test.cc
  simulation_test.cc
  torque_peaks_test.cc
)
target_link_libraries(antenna_tests PRIVATE antenna_io GTest::gtest_main)
target_compile_definitions(antenna_tests PRIVATE
  ANTENNA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ANTENNA_CLI="$<TARGET_FILE:antenna>")
add_dependencies(antenna_tests antenna)
gtest_discover_tests(antenna_tests DISCOVERY_TIMEOUT 60)

# 50 kills of a maneuver job with plots at random moments: the output folder
# is always whole (scripts/kill-test.sh).
add_test(NAME KillTest.OutputFolderIsAlwaysWhole
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/kill-test.sh 50)
set_tests_properties(KillTest.OutputFolderIsAlwaysWhole PROPERTIES
  ENVIRONMENT "ANTENNA=$<TARGET_FILE:antenna>" TIMEOUT 300)

# A Monte Carlo across 2 MPI ranks equals the serial run (scripts/mpi-test.sh);
# where MPI is built, outside the sanitizer build (OpenMPI's own allocations
# are not ours to check).
if(ANTENNA_MPI_BUILT AND NOT ANTENNA_SANITIZE)
  add_test(NAME Mpi.TwoRanksEqualTheSerialRun COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/mpi-test.sh)
  set_tests_properties(Mpi.TwoRanksEqualTheSerialRun PROPERTIES
    ENVIRONMENT "ANTENNA=$<TARGET_FILE:antenna>" TIMEOUT 300)
endif()
