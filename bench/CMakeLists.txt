# Benchmarks: see bench/README.md; bench/run.sh builds (Release) and runs them.
add_executable(bench_ideal bench_ideal.c)
target_compile_options(bench_ideal PRIVATE ${CRANKFILM_WARNINGS})
target_compile_definitions(bench_ideal PRIVATE
  CRANKFILM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_ideal PRIVATE crankfilm)

# A two-revolution smoke run keeps the benchmark building and working.
if(BUILD_TESTING)
  add_test(NAME bench_ideal_smoke COMMAND bench_ideal --revolutions 2 --repeats 1)
  set_tests_properties(bench_ideal_smoke PROPERTIES TIMEOUT 120)
endif()

# One film solve per model and grid (issue 3).
add_executable(bench_film bench_film.c)
target_compile_options(bench_film PRIVATE ${CRANKFILM_WARNINGS})
target_link_libraries(bench_film PRIVATE crankfilm)
if(BUILD_TESTING)
  add_test(NAME bench_film_smoke COMMAND bench_film --solves 3 --repeats 1)
  set_tests_properties(bench_film_smoke PROPERTIES TIMEOUT 120)
endif()

# Reference case A per simulated revolution with each film model (issue 4).
add_executable(bench_joint bench_joint.c)
target_compile_options(bench_joint PRIVATE ${CRANKFILM_WARNINGS})
target_link_libraries(bench_joint PRIVATE crankfilm)
if(BUILD_TESTING)
  add_test(NAME bench_joint_smoke COMMAND bench_joint --revolutions 0.2 --repeats 1 --grid 36x12)
  set_tests_properties(bench_joint_smoke PROPERTIES TIMEOUT 300)
endif()

# The steady-state bearing table and its inverse problem (issue 3).
add_executable(bench_bearing bench_bearing.c)
target_compile_options(bench_bearing PRIVATE ${CRANKFILM_WARNINGS})
target_link_libraries(bench_bearing PRIVATE crankfilm)
if(BUILD_TESTING)
  add_test(NAME bench_bearing_smoke COMMAND bench_bearing --points 3 --repeats 1 --grid 36x12)
  set_tests_properties(bench_bearing_smoke PROPERTIES TIMEOUT 120)
endif()

# Sweep throughput (issue 5): bench_sweep.sh on the program just built.
if(BUILD_TESTING)
  add_test(NAME bench_sweep_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_sweep.sh --cases-short 2 --cases-fvm 2 --jobs 1 --repeats 1)
  set_tests_properties(bench_sweep_smoke PROPERTIES
    ENVIRONMENT "CRANKFILM_BIN=$<TARGET_FILE:crankfilm_cli>" TIMEOUT 300)
endif()
