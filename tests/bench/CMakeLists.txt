# Benchmarks (docs/performance.md): built with -DINTGRL_BUILD_BENCHMARKS=ON,
# never run by ctest. tests/bench/run_all.sh runs them and prints the table.
find_package(benchmark REQUIRED)

# Per derivative evaluation (intgrl's compiled code vs the hand-written
# reference) and the front end (parse + check + sort + compile).
add_executable(intgrl_bench eval_bench.cpp frontend_bench.cpp run_setup_bench.cpp bench_main.cpp)
target_link_libraries(intgrl_bench PRIVATE intgrl_core intgrl_reference benchmark::benchmark)
intgrl_link_modules(intgrl_bench)
target_compile_definitions(intgrl_bench PRIVATE INTGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The hand-written whole run that `intgrl run` is timed against.
add_executable(reference_run reference_run.cpp)
target_link_libraries(reference_run PRIVATE intgrl_reference)

# Prints a stream before and after the optimizer.
add_executable(code_dump code_dump.cpp)
target_link_libraries(code_dump PRIVATE intgrl_core)
intgrl_link_modules(code_dump)

# intgrl sweep against the same runs written by hand, and -j 1 against -j 2
# (docs/performance.md, "Sweeps"): sweep_bench SOURCE_DIR [REPS].
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE intgrl_core intgrl_reference)
intgrl_link_modules(sweep_bench)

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

# The vector math the lanes could call, SLEEF against glibc's libmvec and
# scalar libm: accuracy and speed (docs/performance.md, "Lanes: vector
# math"): vector_math_bench [Google Benchmark options]. Needs AVX-512F.
add_executable(vector_math_bench vector_math_bench.cpp)
target_compile_options(vector_math_bench PRIVATE -mavx2 -mfma -mavx512f)
target_link_libraries(vector_math_bench PRIVATE PkgConfig::SLEEF mvec benchmark::benchmark)

# The hand-written runs as an engineer would build them: g++ -O2
# -march=native (the flags given last win over the build type's).
add_library(intgrl_reference_native STATIC ${PROJECT_SOURCE_DIR}/tests/reference/gimbal_reference.cpp)
target_include_directories(intgrl_reference_native PUBLIC ${PROJECT_SOURCE_DIR}/tests/reference)
target_compile_options(intgrl_reference_native PRIVATE -O2 -march=native)

# Issue 16's sweep targets: lanes on one and two threads against the
# hand-written runs (docs/performance.md, "Lanes: the sweep targets"):
# lanes_bench SOURCE_DIR [REPS].
add_executable(lanes_bench lanes_bench.cpp)
target_link_libraries(lanes_bench PRIVATE intgrl_core intgrl_reference_native)
intgrl_link_modules(lanes_bench)

# The 1-D heat equation of examples/heat/heat.csmp written by hand (RK5, and
# CVODE BDF with the band solver), against which tests/bench/heat_bench.sh
# times intgrl as the model grows (docs/performance.md, "Large models").
add_executable(heat_reference heat_reference.cpp)
target_link_libraries(heat_reference PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixband
                                             SUNDIALS::sunlinsolband)
# g++ -O2, as the issue's hand-written program (after the build type's -O3).
target_compile_options(heat_reference PRIVATE -O2)
