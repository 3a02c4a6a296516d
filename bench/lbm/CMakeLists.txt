# bench_lbm: memory bandwidth (STREAM-like copy/triad) and LBM MLUPS against the bandwidth roofline.
# Run: ./build/bench/lbm/bench_lbm [--quick] [--json FILE]   (see docs/performance.md)
add_executable(bench_lbm bench_lbm.cpp)
target_link_libraries(bench_lbm PRIVATE ballast_lbm OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)

# aa_pattern: in-place (AA) streaming against the two-lattice kernel, same collision, one run
# (issue 7; docs/performance.md). Compiled as the kernels are.
add_executable(aa_pattern aa_pattern.cpp)
target_link_libraries(aa_pattern PRIVATE ballast_lbm OpenMP::OpenMP_CXX)
set_source_files_properties(aa_pattern.cpp PROPERTIES COMPILE_OPTIONS "${BALLAST_KERNEL_FLAGS}")
# Its check as a test: the AA and two-lattice states equal bit for bit (a 24^3 box, 1 and 2 threads).
add_test(NAME aa_pattern_equals_two_lattice COMMAND aa_pattern --size 24 --steps 4 --reps 1 --threads 1,2)
set_tests_properties(aa_pattern_equals_two_lattice PROPERTIES LABELS unit TIMEOUT 120)
