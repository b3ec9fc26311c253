# Benchmarks (docs/performance.md): built with -DINTGRL_BUILD_BENCHMARKS=ON,
# never run by ctest. tests/bench/run_all.sh runs them and prints the table.
find_package(benchmark REQUIRED)

# Per derivative evaluation (intgrl's compiled code vs the hand-written
# reference) and the front end (parse + check + sort + compile).
add_executable(intgrl_bench eval_bench.cpp frontend_bench.cpp run_setup_bench.cpp bench_main.cpp)
target_link_libraries(intgrl_bench PRIVATE intgrl_core intgrl_reference benchmark::benchmark)
target_compile_definitions(intgrl_bench PRIVATE INTGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The hand-written whole run that `intgrl run` is timed against.
add_executable(reference_run reference_run.cpp)
target_link_libraries(reference_run PRIVATE intgrl_reference)

# Prints a stream before and after the optimizer.
add_executable(code_dump code_dump.cpp)
target_link_libraries(code_dump PRIVATE intgrl_core)

# intgrl sweep against the same runs written by hand, and -j 1 against -j 2
# (docs/performance.md, "Sweeps"): sweep_bench SOURCE_DIR [REPS].
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE intgrl_core intgrl_reference)

# The JIT's code cache, whole process: the first run of a listing (compile
# and store) against the second (load), docs/performance.md, "The code
# cache": cache_bench INTGRL SOURCE_DIR [REPS] [EXTRA ARGS...].
add_executable(cache_bench cache_bench.cpp)
target_include_directories(cache_bench PRIVATE ${PROJECT_SOURCE_DIR})

# What an intgrl process costs before it does anything: `intgrl --help` and
# a short run, CPU of the child (docs/performance.md, "Start-up"):
# startup_bench INTGRL SOURCE_DIR [REPS].
add_executable(startup_bench startup_bench.cpp)
target_include_directories(startup_bench PRIVATE ${PROJECT_SOURCE_DIR})
