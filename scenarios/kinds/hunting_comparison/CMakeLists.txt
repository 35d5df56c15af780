# Kind hunting_comparison: each yaw-damper variant's nonlinear and linear critical speeds side by side.
raildyn_module(raildyn_kind_hunting_comparison
  SOURCES hunting_comparison_loader.cpp hunting_comparison_runner.cpp hunting_comparison_report.cpp hunting_comparison_writer.cpp hunting_comparison_kind.cpp
  DEPENDS raildyn_input raildyn_results raildyn_vehicle_run raildyn_kind_eigen raildyn_kind_stability raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS hunting_comparison_kind.hpp)
