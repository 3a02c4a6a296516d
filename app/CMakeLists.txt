add_executable(ballast main.cpp)
target_link_libraries(ballast PRIVATE ballast_coupling CLI11::CLI11)
set_target_properties(ballast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# ballast report runs tools/report/report.py from the source tree.
target_compile_definitions(ballast PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
