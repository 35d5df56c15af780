# Kind damper_comparison: the same rig cases on a reference and candidate dampers.
raildyn_module(raildyn_kind_damper_comparison
  SOURCES comparison_loader.cpp comparison_metrics.cpp comparison_runner.cpp comparison_report.cpp damper_comparison_kind.cpp
  DEPENDS raildyn_input raildyn_results raildyn_kind_damper_rig raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS damper_comparison_kind.hpp)
