ballast_test(lbm_tests LABEL unit LIBS ballast_lbm SOURCES
  test_relaxation.cpp
  test_poiseuille.cpp
  test_taylor_green.cpp
  test_power_law_pipe.cpp
  test_mass_conservation.cpp
  test_tgv1600.cpp
  turbulence/test_k_epsilon.cpp)

# Driver for the long validation runs in cases/validation/ (results in docs/validation.md).
add_executable(lbm_validation validation_main.cpp)
target_link_libraries(lbm_validation PRIVATE ballast_lbm)

# Slower validation tests (ctest -L validation).
ballast_test(lbm_validation_tests LABEL validation LIBS ballast_lbm SOURCES
  test_tgv1600_validation.cpp
  turbulence/test_turbulent_pipe.cpp)
