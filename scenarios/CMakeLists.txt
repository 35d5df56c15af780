# Scenario kinds, the runner, the CVODE simulator, input (YAML with units),
# results (HDF5) and the `raildyn` command line.
add_library(raildyn_scenarios
  input/units.cpp
  input/yaml_reader.cpp
  input/damper_loader.cpp
  input/maxwell_loader.cpp
  input/vehicle_loader.cpp
  kinds/damper_characterization/characterization_runner.cpp
  kinds/damper_characterization/maxwell_fit.cpp
  kinds/damper_characterization/characterization_loader.cpp
  kinds/damper_characterization/characterization_report.cpp
  sim/cvode_integrator.cpp
  sim/compiled_kernels.cpp
  sim/kinematic_reduction.cpp
  sim/small_dense.cpp
  sim/reduced_linear_solver.cpp
  sim/sparsity_pattern.cpp
  sim/grouped_jacobian.cpp
  io/result_file.cpp
  kinds/damper_rig/motion.cpp
  kinds/damper_rig/rig_simulation.cpp
  kinds/damper_rig/rig_summary.cpp
  kinds/damper_rig/rig_runner.cpp
  kinds/damper_rig/rig_report.cpp
  kinds/damper_rig/rig_loader.cpp
  kinds/damper_comparison/comparison_loader.cpp
  kinds/damper_comparison/comparison_metrics.cpp
  kinds/damper_comparison/comparison_runner.cpp
  kinds/damper_comparison/comparison_report.cpp
  kinds/contact/contact_loader.cpp
  kinds/contact/contact_runner.cpp
  kinds/contact/contact_writer.cpp
  kinds/contact/contact_report.cpp
  kinds/contact/contact_summary.cpp
  kinds/track/track_loader.cpp
  kinds/track/track_runner.cpp
  kinds/track/track_writer.cpp
  kinds/track/track_report.cpp
  kinds/eigen/small_signal.cpp
  kinds/eigen/linearization.cpp
  kinds/eigen/modal_analysis.cpp
  kinds/eigen/speed_analysis.cpp
  kinds/eigen/critical_speed.cpp
  kinds/eigen/eigen_loader.cpp
  kinds/eigen/eigen_runner.cpp
  kinds/eigen/eigen_writer.cpp
  kinds/eigen/eigen_report.cpp
  kinds/vehicle_run/vehicle_system.cpp
  kinds/vehicle_run/vehicle_input.cpp
  kinds/time_domain/time_domain_loader.cpp
  kinds/time_domain/time_domain_runner.cpp
  kinds/time_domain/time_domain_writer.cpp
  kinds/time_domain/en14363_evaluation.cpp
  kinds/time_domain/en14363_report.cpp
  kinds/time_domain/time_domain_summary.cpp
  kinds/eigen/eigen_summary.cpp
  kinds/stability/ramp_method.cpp
  kinds/stability/study_input.cpp
  kinds/stability/stability_loader.cpp
  kinds/stability/stability_runner.cpp
  kinds/stability/stability_report.cpp
  kinds/stability/stability_writer.cpp
  kinds/comparison/hunting_comparison_loader.cpp
  kinds/comparison/hunting_comparison_runner.cpp
  kinds/comparison/hunting_comparison_report.cpp
  kinds/comparison/hunting_comparison_writer.cpp
  kinds/curving/curve_geometry.cpp
  kinds/curving/safety_criteria.cpp
  kinds/curving/curving_loader.cpp
  kinds/curving/curving_runner.cpp
  kinds/curving/curving_summary.cpp
  kinds/curving/curving_writer.cpp
  kinds/ride/ride_loader.cpp
  kinds/ride/ride_runner.cpp
  kinds/ride/ride_summary.cpp
  kinds/ride/ride_writer.cpp
  scenario_file.cpp
  summary_keys.cpp
  expectations.cpp
  input/any_quantity.cpp
  input/text_list.cpp
  kinds/sweep/sweep_loader.cpp
  kinds/sweep/sweep_table.cpp
  input/csv_table.cpp
  criteria/filters.cpp
  criteria/spectrum.cpp
  criteria/running_stability.cpp
  criteria/ride_comfort.cpp
)
target_include_directories(raildyn_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raildyn_scenarios
  PUBLIC raildyn_damper raildyn_wheelrail raildyn_track raildyn_vehicle yaml-cpp::yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE raildyn_warnings SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::KLU
          SUNDIALS::sunnonlinsolfixedpoint hdf5::hdf5)
target_compile_definitions(raildyn_scenarios PUBLIC RAILDYN_VERSION="${PROJECT_VERSION}")

add_executable(raildyn cli/main.cpp cli/commands.cpp cli/run_support.cpp cli/run_damper_rig.cpp
  cli/run_damper_characterization.cpp cli/run_damper_comparison.cpp cli/setup_commands.cpp cli/contact_command.cpp cli/track_command.cpp
  cli/run_eigen.cpp cli/run_time_domain.cpp cli/run_curving.cpp cli/run_ride.cpp
  cli/run_stability.cpp cli/run_hunting_comparison.cpp cli/child_processes.cpp cli/run_sweep.cpp cli/regress_command.cpp)
target_link_libraries(raildyn PRIVATE raildyn_scenarios CLI11::CLI11 raildyn_warnings)
target_compile_definitions(raildyn PRIVATE
  RAILDYN_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot/raildyn_plot.py")
