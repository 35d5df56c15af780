# The runner, in layers (each folder one module; see raildyn_module in the top-level
# CMakeLists): the simulator, criteria and result files depend on nothing of ours;
# input on the physics; the vehicle-in-time runner on input and the simulator; one
# folder per scenario kind; the registry that lists the kinds; the command line.
# Shipped scenario files live in data/, the plot scripts in plot/.
add_subdirectory(sim)
add_subdirectory(criteria)
add_subdirectory(results)
add_subdirectory(input)
add_subdirectory(vehicle_run)
foreach(kind damper_rig damper_characterization damper_comparison contact track time_domain eigen stability
             hunting_comparison curving ride sweep)
  add_subdirectory(kinds/${kind})
endforeach()
add_subdirectory(registry)

# Everything a scenario run links: the registry and, through it, every kind.
add_library(raildyn_scenarios INTERFACE)
target_link_libraries(raildyn_scenarios INTERFACE raildyn_registry)
target_compile_definitions(raildyn_scenarios INTERFACE RAILDYN_VERSION="${PROJECT_VERSION}")

add_subdirectory(cli)
