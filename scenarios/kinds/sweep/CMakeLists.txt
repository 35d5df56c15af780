# Kind sweep: grids or lists over any key path of a base scenario (the registry loads the base).
raildyn_module(raildyn_kind_sweep
  SOURCES sweep_loader.cpp sweep_table.cpp sweep_kind.cpp
  DEPENDS raildyn_input raildyn_results raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp
  PUBLIC_HEADERS sweep_kind.hpp)
