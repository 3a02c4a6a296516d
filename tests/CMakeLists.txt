# One test executable per library, each mirroring its source tree. Tests are labelled so that
# `ctest -L unit` (fast, sanitizer-friendly) and `ctest -L validation` can be run separately.
include(GoogleTest)
function(ballast_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
  if(T_LABEL STREQUAL "unit")
    set_property(GLOBAL APPEND PROPERTY BALLAST_UNIT_TEST_TARGETS ${name})
  endif()
endfunction()

foreach(sub lbm dem coupling app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

# `cmake --build B --target unit_tests`: what `ctest -L unit -LE paraview` runs (the unit
# executables, and the ballast front end that the unit-labelled script tests call), without the
# validation executables.
# tools/test.sh's sanitizer build uses it; an executable left unbuilt shows up in ctest only as an
# unlabelled *_NOT_BUILT entry, which `-L unit` leaves out.
get_property(ballast_unit_targets GLOBAL PROPERTY BALLAST_UNIT_TEST_TARGETS)
add_custom_target(unit_tests)
add_dependencies(unit_tests ${ballast_unit_targets} ballast)
