# Kind damper_rig: a damper on a test rig (sine, triangle and measured motions).
raildyn_module(raildyn_kind_damper_rig
  SOURCES motion.cpp rig_simulation.cpp rig_summary.cpp rig_runner.cpp rig_report.cpp rig_loader.cpp damper_rig_kind.cpp
  DEPENDS raildyn_damper raildyn_input raildyn_results raildyn_sim raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS damper_rig_kind.hpp motion.hpp rig_loader.hpp rig_report.hpp rig_runner.hpp rig_scenario.hpp
    rig_simulation.hpp rig_summary.hpp)
