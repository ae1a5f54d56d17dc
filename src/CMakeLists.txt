# The model, linear analysis and jobs: everything but Ceres and the I/O.
add_library(antenna_core STATIC
  core/run_control.cc
  core/parallel_for.cc
  core/option_schema.cc
  analysis/settling.cc
  model/parameters.cc
  model/cantilever.cc
  model/mast_sensors.cc
  sim/appendix_checks.cc
  sim/input_shaping.cc
  model/kinetic_energy_coefficients.cc
  model/antenna_model.cc
  linear/linearization.cc
  linear/eigen_analysis.cc
  linear/state_space.cc
  linear/frequency_response.cc
  dynamics/lagrange.cc
  dynamics/mass_matrix_series.cc
  sim/torque_profile.cc
  sim/integrator.cc
  sim/dop853.cc
  sim/sundials_integrator.cc
  sim/simulation.cc
  sim/rigid_body_loads.cc
  design/closed_loop.cc
  design/output_feedback.cc
  design/eigop.cc
  design/closed_loop_response.cc
  design/torque_peaks.cc
  design/controller.cc
  design/controller_registry.cc
  design/controllers/state_feedback.cc
  design/controllers/measured_states.cc
  design/formulation.cc
  design/formulation_registry.cc
  design/member_measures.cc
  design/objectives/min_norm.cc
  design/objectives/max_decay.cc
  design/objectives/min_peak_torque.cc
  design/objectives/max_damping.cc
  design/constraints/decay.cc
  design/constraints/damping.cc
  design/constraints/windows.cc
  design/constraints/torque.cc
  design/constraints/bandwidth.cc
  design/constraints/smoothed_decay.cc
  design/objectives/max_smoothed_decay.cc
  design/smoothed_abscissa.cc
  design/recheck.cc
  design/multi_start.cc
  robust/uncertainty.cc
  robust/loop_margins.cc
  jobs/modes_job.cc
  jobs/maneuver_job.cc
  jobs/response_job.cc
  jobs/montecarlo_job.cc
  sim/slew.cc
  jobs/slew_job.cc
)
target_include_directories(antenna_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunnonlinsolfixedpoint)
# SLICOT (Fortran 77, no CMake config): the library and its LAPACK and BLAS.
find_library(SLICOT_LIBRARY slicot REQUIRED)
find_package(LAPACK REQUIRED)
target_link_libraries(antenna_core PUBLIC Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunnonlinsolfixedpoint ${SLICOT_LIBRARY} LAPACK::LAPACK)
target_compile_options(antenna_core PRIVATE -Wall -Wextra -Wpedantic)

# Ceres lives in its own small translation units: its headers alone cost about
# a minute of compile time per file.
add_library(antenna_identification STATIC
  model/mast_identification.cc
  jobs/identify_job.cc
)
target_link_libraries(antenna_identification PUBLIC antenna_core PRIVATE Ceres::ceres)
target_compile_options(antenna_identification PRIVATE -Wall -Wextra)

# The optimization solvers (each adapter in its own small translation unit)
# and the design job that uses them.
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(antenna_solvers STATIC design/nlp_solver.cc design/kkt_check.cc design/nlopt_solver.cc design/ipopt_solver.cc design/solve_gain_problem.cc
            jobs/design_job.cc jobs/robust_design.cc design/slew_design.cc jobs/slew_design_job.cc)
target_link_libraries(antenna_solvers PUBLIC antenna_core PRIVATE NLopt::nlopt PkgConfig::IPOPT)
target_compile_options(antenna_solvers PRIVATE -Wall -Wextra)

# The finite-element mast (fe/): sparse M, K with Eigen, the lowest modes by
# Spectra's shift-invert Lanczos on a SuiteSparse CHOLMOD factor, and the
# jobs that use them. Only fe/sparse_modes.cc sees CHOLMOD and Spectra.
find_package(spectra REQUIRED CONFIG)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(antenna_fe STATIC fe/beam.cc fe/sparse_modes.cc fe/fe_system.cc fe/fe_analysis.cc fe/fe_maneuver.cc
            jobs/fe_modes_job.cc)
target_link_libraries(antenna_fe PUBLIC antenna_core PRIVATE Spectra::Spectra ${CHOLMOD_LIBRARY}
  ${SUITESPARSE_CONFIG_LIBRARY})
target_include_directories(antenna_fe PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_compile_options(antenna_fe PRIVATE -Wall -Wextra)

# Problem files in, summaries out: the only code that touches files.
# io/ reads YAML, writes JSON, folders and plots; kinds/ are the job kinds
# (each kind's reader, summary, tables and plots) and their registry with
# LoadProblem (kinds/problem.h); drivers/ run problems and write folders.
add_library(antenna_io STATIC
  io/yaml_reader.cc
  io/json_format.cc
  io/output_files.cc
  io/output_folder.cc
  io/cleanup.cc
  io/plots.cc
  kinds/problem.cc
  kinds/problem_reading.cc
  kinds/kind_support.cc
  kinds/identify_kind.cc
  kinds/modes_kind.cc
  kinds/maneuver_kind.cc
  kinds/response_kind.cc
  kinds/design_kind.cc
  kinds/montecarlo_kind.cc
  kinds/fe_modes_kind.cc
  kinds/slew_kind.cc
  kinds/slew_design_kind.cc
  drivers/run_job.cc
  drivers/reproduce.cc
  drivers/compare_designs.cc
  drivers/golden.cc
  drivers/benchmark.cc
  drivers/merge.cc
  drivers/mpi_ranks.cc
)
target_link_libraries(antenna_io PUBLIC antenna_core antenna_identification antenna_solvers antenna_fe
  yaml-cpp nlohmann_json::nlohmann_json)
target_compile_options(antenna_io PRIVATE -Wall -Wextra -Wpedantic)
# The version and build type go into every output marker and summary.
target_compile_definitions(antenna_io PUBLIC ANTENNA_VERSION="${PROJECT_VERSION}"
  ANTENNA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# MPI (OpenMPI from Debian): built by default when CMake finds it; only
# drivers/mpi_ranks.cc sees it.
option(ANTENNA_WITH_MPI "Build MPI support (mpirun -n R antenna run) when MPI is found" ON)
if(ANTENNA_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(antenna_io PRIVATE MPI::MPI_CXX)
  set_source_files_properties(drivers/mpi_ranks.cc PROPERTIES COMPILE_DEFINITIONS ANTENNA_WITH_MPI)
  message(STATUS "antenna: MPI support on (${MPI_CXX_LIBRARIES})")
else()
  message(STATUS "antenna: MPI support off")
endif()
set(ANTENNA_MPI_BUILT ${MPI_CXX_FOUND} PARENT_SCOPE)

add_executable(antenna cli/main.cc cli/commands.cc)
target_link_libraries(antenna PRIVATE antenna_io CLI11::CLI11)
target_compile_options(antenna PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(antenna PRIVATE ANTENNA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(antenna_io PUBLIC Threads::Threads)
# GCC 12 reports false -Wmaybe-uninitialized inside Boost.Odeint's steppers.
set_source_files_properties(sim/integrator.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
