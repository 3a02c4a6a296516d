ballast_test(coupling_tests LABEL unit LIBS ballast_coupling SOURCES
  scene/test_case_reader.cpp
  scene/test_derived.cpp
  scene/test_case_fuzz.cpp
  run/test_inlet_law.cpp
  run/test_restart.cpp
  run/test_instability.cpp
  run/test_hydrostatic.cpp
  run/test_series_flux.cpp
  run/test_stone_scene.cpp
  run/test_sweep.cpp
  analysis/test_pickup.cpp
  analysis/test_stages.cpp
  analysis/test_pump_sizing.cpp
  analysis/test_pickup_estimate.cpp
  output/test_output.cpp)
target_compile_definitions(coupling_tests PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BALLAST_BINARY="$<TARGET_FILE:ballast>")
add_dependencies(coupling_tests ballast)

# The resolved route (coupling/resolved/): its own executable, so the slower sphere tests build
# and run apart from the scene and output tests.
ballast_test(resolved_tests LABEL unit LIBS ballast_coupling SOURCES
  resolved/test_resolved_coupling.cpp
  resolved/test_lubrication.cpp
  resolved/test_sphere_mapping.cpp
  resolved/test_drag_convergence.cpp
  resolved/test_drag_reference.cpp)
# The sphere-array drag, fixed-sphere drag and coupled settling array take ~30-60 s each: label
# validation (Release only; the sanitizer pass runs the unit label).
ballast_test(resolved_validation_tests LABEL validation LIBS ballast_coupling SOURCES
  resolved/test_periodic_sphere_drag.cpp
  resolved/test_fixed_sphere_drag.cpp
  resolved/test_settling_array.cpp
  resolved/test_settling_box.cpp
  resolved/SettlingBox.cpp)
# The closed-box settling at 8/12/16/24 cells per diameter (cases/resolved/settling_box.sh).
add_executable(settling_box_study resolved/settling_box_study.cpp resolved/SettlingBox.cpp)
target_link_libraries(settling_box_study PRIVATE ballast_coupling CLI11::CLI11)

# The default pick-up scene against the paper, and stopped at its pick-up; a group stopped at 80 %
# out (~17 s): label validation.
ballast_test(pickup_scene_tests LABEL validation LIBS ballast_coupling SOURCES run/test_pickup_scene.cpp)
target_compile_definitions(pickup_scene_tests PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

ballast_test(coupling_hard_case LABEL validation LIBS ballast_coupling SOURCES run/test_hard_case.cpp)
target_compile_definitions(coupling_hard_case PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Soak (issue 9): the default pick-up scene repeated in one process: every repetition's fluid-mass
# series bit-identical to the first, no resident-memory growth. The short form here (3 repetitions
# of 1.5 s); the hour-long form is in docs/stability.md.
add_executable(soak_default_scene run/soak.cpp)
target_link_libraries(soak_default_scene PRIVATE ballast_coupling CLI11::CLI11)
target_compile_definitions(soak_default_scene PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME soak_default_scene_short
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
    $<TARGET_FILE:soak_default_scene> --repeat 3 --set run.end_time_s=1.5 --out soak_short
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(soak_default_scene_short PROPERTIES LABELS validation TIMEOUT 300)

# SIGKILL in the middle of a run with stones: whole files, a restartable checkpoint, the same
# series.csv byte for byte as an uninterrupted run.
add_test(NAME run_killed_and_restarted
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
    sh ${CMAKE_CURRENT_SOURCE_DIR}/run/kill_and_restart.sh $<TARGET_FILE:ballast>
       ${CMAKE_CURRENT_SOURCE_DIR}/run/tiny_stone_pipe.toml ${CMAKE_CURRENT_BINARY_DIR}/killed_run)
set_tests_properties(run_killed_and_restarted PROPERTIES LABELS validation TIMEOUT 300)

# SIGKILL at five spread-out moments, with output and checkpoints every step so that kills land
# during writes: every file left is whole, every restart matches the uninterrupted series.csv
# (it found a checkpoint written just after a stone left the pipe that could not restart).
add_test(NAME run_killed_at_random_moments
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
    sh ${CMAKE_CURRENT_SOURCE_DIR}/run/kill_at_random.sh $<TARGET_FILE:ballast>
       ${CMAKE_CURRENT_SOURCE_DIR}/run/tiny_stone_pipe.toml ${CMAKE_CURRENT_BINARY_DIR}/killed_at_random)
set_tests_properties(run_killed_at_random_moments PROPERTIES LABELS validation TIMEOUT 600)

# A full disk (file-size limit): exit code 4, no half files, the last checkpoint restarts.
add_test(NAME run_disk_full
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
    bash ${CMAKE_CURRENT_SOURCE_DIR}/run/disk_full.sh $<TARGET_FILE:ballast>
       ${CMAKE_CURRENT_SOURCE_DIR}/run/tiny_stone_pipe.toml ${CMAKE_CURRENT_BINARY_DIR}/disk_full)
set_tests_properties(run_disk_full PROPERTIES LABELS validation TIMEOUT 300)

# ballast report (tools/report/report.py) on a synthetic tree of runs: the pairing row with the
# difference the fixture gives, the figures, exit 2 without runs; `ballast report` passes it on.
add_test(NAME report_on_fixture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis/check_report.sh ${CMAKE_CURRENT_SOURCE_DIR}/analysis/report_fixture.py
    ${PROJECT_SOURCE_DIR}/tools/report/report.py ${CMAKE_CURRENT_BINARY_DIR}/report_fixture)
set_tests_properties(report_on_fixture PROPERTIES LABELS unit TIMEOUT 300)
# The Table 2 ensemble's pick-up (tools/report/table2_ensemble.py) on synthetic residuals that are
# linear in U, whose 0.2 crossings are known in closed form.
add_test(NAME table2_ensemble_on_fixture
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_table2_ensemble.py
    ${PROJECT_SOURCE_DIR}/tools/report/table2_ensemble.py ${CMAKE_CURRENT_BINARY_DIR}/table2_ensemble_fixture)
set_tests_properties(table2_ensemble_on_fixture PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME ballast_report_exit_code
  COMMAND sh -c "mkdir -p report_empty && $<TARGET_FILE:ballast> report report_empty; test $? -eq 2"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ballast_report_exit_code PROPERTIES LABELS unit TIMEOUT 60)

# ParaView really opens what the code writes: pvpython reads the .pvd series of a short run.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  add_test(NAME paraview_opens_fluid_series
    COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
      sh -c "rm -rf pv_out && $<TARGET_FILE:ballast> run ${PROJECT_SOURCE_DIR}/tests/coupling/output/tiny_pipe.toml --out pv_out -q && ${PVPYTHON} ${PROJECT_SOURCE_DIR}/tests/coupling/output/check_fluid_series.py pv_out"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(paraview_opens_fluid_series PROPERTIES LABELS "unit;paraview" TIMEOUT 300)
  add_test(NAME paraview_opens_stone_series
    COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
      sh -c "rm -rf pv_stones && $<TARGET_FILE:ballast> run ${PROJECT_SOURCE_DIR}/tests/coupling/run/tiny_stone_pipe.toml --out pv_stones -q && ${PVPYTHON} ${PROJECT_SOURCE_DIR}/tests/coupling/output/check_stone_series.py pv_stones"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(paraview_opens_stone_series PROPERTIES LABELS "unit;paraview" TIMEOUT 300)
  # The flow of a drag calibration run (ballast drag --vtk-every): the sphere's cells, the inlet
  # stream and the spacing in units of D and U (tests/coupling/output/check_drag_series.py).
  add_test(NAME paraview_opens_drag_series
    COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
      sh -c "rm -rf pv_drag && $<TARGET_FILE:ballast> drag --re 10 --cells-per-diameter 8 --width 4 --length 6 --vtk-every 300 --out pv_drag && ${PVPYTHON} ${PROJECT_SOURCE_DIR}/tests/coupling/output/check_drag_series.py pv_drag/re10_n1_d8 8"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(paraview_opens_drag_series PROPERTIES LABELS "unit;paraview" TIMEOUT 300)
  # tools/report/axial_balance.py on a synthetic frame whose axial balance is known by hand.
  add_test(NAME axial_balance_on_fixture
    COMMAND ${PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_axial_balance.py
      ${PROJECT_SOURCE_DIR}/tools/report/axial_balance.py ${PVPYTHON} ${CMAKE_CURRENT_BINARY_DIR}/axial_balance_fixture)
  set_tests_properties(axial_balance_on_fixture PROPERTIES LABELS "unit;paraview" TIMEOUT 120)
endif()

# The unresolved route (coupling/unresolved/): void fraction, force models, coupling loop.
ballast_test(unresolved_tests LABEL unit LIBS ballast_coupling SOURCES
  unresolved/test_void_fraction.cpp
  unresolved/test_forces.cpp
  unresolved/test_drag_table.cpp
  unresolved/test_turbulent_dispersion.cpp)
ballast_test(unresolved_coupling_tests LABEL unit LIBS ballast_coupling SOURCES
  unresolved/test_unresolved_coupling.cpp)
# Settling and packed bed: ~20 s in Release, label validation (the sanitizer pass skips them).
ballast_test(unresolved_validation_tests LABEL validation LIBS ballast_coupling SOURCES
  unresolved/test_unresolved_validation.cpp)

# Parallel output (issue 8): ranks write .vti pieces and a .pvti; ParaView opens it as one image
# equal to the undivided run. Label mpi (and paraview): not in the sanitizer pass.
if(BALLAST_MPI AND PVPYTHON)
  add_executable(write_decomposed_fluid output/write_decomposed_fluid.cpp)
  target_link_libraries(write_decomposed_fluid PRIVATE ballast_coupling ballast_lbm_mpi)
  add_test(NAME paraview_opens_decomposed_fluid
    COMMAND sh -c "rm -rf pv_pieces && ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 --oversubscribe $<TARGET_FILE:write_decomposed_fluid> pv_pieces && ${PVPYTHON} ${PROJECT_SOURCE_DIR}/tests/coupling/output/check_decomposed_fluid.py pv_pieces"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(paraview_opens_decomposed_fluid PROPERTIES LABELS "mpi;paraview" TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # `mpirun -np N ballast-mpi run` against `ballast run` (tests/coupling/run/mpi_run.sh): the tiny
  # slurry pipe on 2 ranks, and the tiny stone pipe (unresolved route, replicated DEM) on 2 and 4
  # ranks with its stones resting across the block faces (screen at 0.13 m: the two kernels span
  # planes 11-17 of 30, so both stones straddle the face between planes 14 and 15 of 2 blocks and
  # two faces of 4 blocks).
  set(mpi_run sh ${PROJECT_SOURCE_DIR}/tests/coupling/run/mpi_run.sh $<TARGET_FILE:ballast> $<TARGET_FILE:ballast-mpi>
      ${MPIEXEC_EXECUTABLE} ${PVPYTHON})
  add_test(NAME ballast_run_on_two_ranks
    COMMAND ${mpi_run} ${PROJECT_SOURCE_DIR}/tests/coupling/output/tiny_pipe.toml ranks_run 0.5 1.0 2
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  foreach(np 2 4)
    add_test(NAME ballast_stones_on_${np}_ranks
      COMMAND ${mpi_run} ${PROJECT_SOURCE_DIR}/tests/coupling/run/tiny_stone_pipe.toml stones_ranks_run_${np} 0.2 0.4 ${np}
        --set stones.screen_height_m=0.13
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  # The same with the DEM divided into slabs, one per rank (coupling.dem_decomposition = "slabs",
  # dem/parallel/DistributedWorld.h), and a group of 12 stones touching on the screen: lifted
  # through the faces at 0.15 m (2 ranks) and 0.16 m (4 ranks) they move between ranks in the DEM
  # sub-steps with their contacts (5 and 90 moves on 2 and 4 ranks), and the results are still
  # those of one World; the checkpoint at 0.2 s joins the slabs' contacts, and the restart from it
  # is bit for bit (mpi_run.sh; it checks that some stones moved).
  foreach(np 2 4)
    add_test(NAME ballast_stones_in_slabs_on_${np}_ranks
      COMMAND ${mpi_run} ${PROJECT_SOURCE_DIR}/tests/coupling/run/tiny_stone_pipe.toml stones_slabs_run_${np} 0.2 0.4 ${np}
        --set stones.screen_height_m=0.13 --set stones.count=12 --set coupling.dem_decomposition=slabs
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  # The tiny resolved pipe (tests/coupling/run/tiny_resolved_pipe.toml: three 15 mm stones resting
  # across the face between planes 23 and 24 of 48, lifted across it): the mapping onto the ghost
  # planes, the refill next to a face, the momentum exchange's per-plane sums and the gap
  # viscosities of the lubrication (coupling/resolved/).
  foreach(np 2 4)
    add_test(NAME ballast_resolved_stones_on_${np}_ranks
      COMMAND ${mpi_run} ${PROJECT_SOURCE_DIR}/tests/coupling/run/tiny_resolved_pipe.toml resolved_ranks_run_${np} 0.2 0.4 ${np}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  # The same in DEM slabs (coupling/parallel/DemSlabs.h): the lubrication of each stone on its
  # owner, its partners found by id among the slab's stones and ghosts, whose velocities are
  # refreshed after every DEM step.
  foreach(np 2 4)
    add_test(NAME ballast_resolved_stones_in_slabs_on_${np}_ranks
      COMMAND ${mpi_run} ${PROJECT_SOURCE_DIR}/tests/coupling/run/tiny_resolved_pipe.toml resolved_slabs_run_${np} 0.2 0.4 ${np}
        --set coupling.dem_decomposition=slabs
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  set_tests_properties(ballast_run_on_two_ranks ballast_stones_on_2_ranks ballast_stones_on_4_ranks
    ballast_stones_in_slabs_on_2_ranks ballast_stones_in_slabs_on_4_ranks
    ballast_resolved_stones_in_slabs_on_2_ranks ballast_resolved_stones_in_slabs_on_4_ranks
    ballast_resolved_stones_on_2_ranks ballast_resolved_stones_on_4_ranks PROPERTIES
    LABELS "mpi;paraview" TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# Needs MPI only (no pvpython):
if(BALLAST_MPI)
  # The DEM divided into slabs, one per rank, stones moving between ranks with their contact
  # history (dem/parallel/DistributedWorld.h over MPI): bit-identical to one World holding every
  # stone (tests/coupling/parallel/dem_slabs_on_ranks.cpp).
  add_executable(dem_slabs_on_ranks parallel/dem_slabs_on_ranks.cpp)
  target_link_libraries(dem_slabs_on_ranks PRIVATE ballast_dem ballast_lbm_mpi)
  foreach(np 2 3)
    add_test(NAME dem_slabs_on_${np}_ranks
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe $<TARGET_FILE:dem_slabs_on_ranks>)
    set_tests_properties(dem_slabs_on_${np}_ranks PROPERTIES LABELS mpi TIMEOUT 300
      ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
  # analysis.stop_at_pickup on 2 ranks (tests/coupling/run/mpi_stop.sh): one stone of the tiny
  # stone pipe across the block face, lifted at t = 0.29 s; every block stops at the one-rank step.
  add_test(NAME ballast_stop_at_pickup_on_2_ranks
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/coupling/run/mpi_stop.sh $<TARGET_FILE:ballast> $<TARGET_FILE:ballast-mpi>
      ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/coupling/run/tiny_stone_pipe.toml stop_ranks_run 2
      --set stones.count=1 --set stones.screen_height_m=0.13
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(ballast_stop_at_pickup_on_2_ranks PROPERTIES LABELS mpi TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
