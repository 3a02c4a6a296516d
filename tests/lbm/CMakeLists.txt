ballast_test(lbm_tests LABEL unit LIBS ballast_lbm SOURCES
  test_relaxation.cpp
  test_poiseuille.cpp)
