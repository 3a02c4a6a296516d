add_executable(ballast main.cpp)
target_link_libraries(ballast PRIVATE ballast_coupling CLI11::CLI11)
set_target_properties(ballast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
