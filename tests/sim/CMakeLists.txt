# The simulator (scenarios/sim): the grouped sparse Jacobian on hs_emu (about 5 s:
# two vehicle models with their contact tables).
raildyn_add_test(test_sparse_jacobian
  SOURCES test_sparse_jacobian.cpp
  LIBS raildyn_scenarios
  LABELS sim)
raildyn_add_test(test_integration_methods
  SOURCES test_integration_methods.cpp
  LIBS raildyn_scenarios
  LABELS sim)
raildyn_add_test(test_compiled_kernels
  SOURCES test_compiled_kernels.cpp
  LIBS raildyn_scenarios
  LABELS sim)
raildyn_add_test(test_kinematic_reduction
  SOURCES test_kinematic_reduction.cpp
  LIBS raildyn_scenarios
  LABELS sim)
raildyn_add_test(test_small_dense
  SOURCES test_small_dense.cpp
  LIBS raildyn_scenarios
  LABELS sim)
