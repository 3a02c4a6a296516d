# The command line itself (app/main.cpp): what `ballast --version` and `ballast check` print.

# `ballast --version` names the build that made a result, as every summary.json does.
add_test(NAME ballast_version
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_version.sh $<TARGET_FILE:ballast> ${PROJECT_SOURCE_DIR} $<CONFIG>)
# `ballast check` prints its "stop" line exactly when analysis.stop_at_pickup is on.
add_test(NAME ballast_check_stop_line
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_stop_line.sh $<TARGET_FILE:ballast> ${PROJECT_SOURCE_DIR})
set_tests_properties(ballast_version ballast_check_stop_line PROPERTIES LABELS unit TIMEOUT 300)
