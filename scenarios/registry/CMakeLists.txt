# The scenario registry: a file's `kind:` chooses the kind that loads it; the
# summary-key contract and `expect:` blocks.
raildyn_module(raildyn_registry
  SOURCES scenario_file.cpp summary_keys.cpp expectations.cpp
  DEPENDS raildyn_input raildyn_kind_damper_rig raildyn_kind_damper_characterization raildyn_kind_damper_comparison
          raildyn_kind_contact raildyn_kind_track raildyn_kind_eigen raildyn_kind_time_domain raildyn_kind_stability
          raildyn_kind_hunting_comparison raildyn_kind_curving raildyn_kind_ride raildyn_kind_sweep
  PUBLIC_LIBS nlohmann_json::nlohmann_json)
