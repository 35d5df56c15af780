# The simulator: first-order systems y' = f(t, y) advanced by CVODE (BDF with KLU
# and the kinematic reduction, or Adams). Depends on nothing of ours.
raildyn_module(raildyn_sim
  SOURCES cvode_integrator.cpp compiled_kernels.cpp kinematic_reduction.cpp small_dense.cpp
          reduced_linear_solver.cpp sparsity_pattern.cpp grouped_jacobian.cpp
  PUBLIC_LIBS Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse
  PRIVATE_LIBS fmt::fmt SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolklu SUNDIALS::KLU
               SUNDIALS::sunnonlinsolfixedpoint
  PUBLIC_HEADERS cvode_integrator.hpp first_order_system.hpp)
