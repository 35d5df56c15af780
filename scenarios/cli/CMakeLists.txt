# The `raildyn` command line. Built into build/<preset>/scenarios/raildyn.
add_executable(raildyn main.cpp commands.cpp setup_commands.cpp contact_command.cpp track_command.cpp
  regress_command.cpp)
target_link_libraries(raildyn PRIVATE raildyn_scenarios raildyn_kind_track CLI11::CLI11 raildyn_warnings)
set_target_properties(raildyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/scenarios)
target_compile_definitions(raildyn PRIVATE RAILDYN_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scenarios/plot/raildyn_plot.py")
set_property(GLOBAL APPEND PROPERTY RAILDYN_MODULES "raildyn scenarios/cli : raildyn_registry raildyn_kind_track | ")
