# The scenario registry: a file's `kind:` chooses the kind (scenario_kinds.hpp, the
# one list) that loads, checks and runs it; the summary-key contract.
raildyn_module(raildyn_registry
  SOURCES scenario_file.cpp
  DEPENDS raildyn_input raildyn_run ${RAILDYN_SCENARIO_KIND_TARGETS}
  PUBLIC_LIBS nlohmann_json::nlohmann_json
  PUBLIC_HEADERS scenario_file.hpp summary_keys.hpp)
