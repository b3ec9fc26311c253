# intgrl: an interpreter for IBM CSMP III and DSL/VS simulation listings.
cmake_minimum_required(VERSION 3.25)
project(intgrl VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(INTGRL_BUILD_TESTS "Build the unit and golden tests" ON)
option(INTGRL_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" OFF)

# Results must be bit-identical across CPUs and compilers: never fuse a
# multiply and an add into an FMA, never reassociate.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)
# GCC 12 warns -Wrestrict inside libstdc++ for "literal" + std::string once
# inlined (GCC bug 105329, a false positive); it hides real warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# Executables are not position-independent: the static LLVM of the JIT
# tier makes a PIE carry about 110,000 relative relocations, which the
# loader applies (and whose pages it dirties) at every start, about half of
# the 25 ms an `intgrl run` of a small listing took (docs/performance.md).
include(CheckPIESupported)
check_pie_supported()
set(CMAKE_POSITION_INDEPENDENT_CODE OFF)

# Sanitizers (docs/diagnostics.md, "Proof: fuzzing and sanitizers"):
# -DINTGRL_SANITIZE=ON builds everything, tests included, with
# AddressSanitizer and UndefinedBehaviorSanitizer; -DINTGRL_FUZZ=ON (clang)
# does the same and adds libFuzzer coverage and the target tests/fuzz, so
# one build directory gives both the sanitizer suite and the fuzzer (.ci/run).
# Keep it apart from the normal build directory.
option(INTGRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INTGRL_FUZZ "Build the libFuzzer target intgrl_fuzz (clang; implies INTGRL_SANITIZE)" OFF)
if(INTGRL_SANITIZE OR INTGRL_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(INTGRL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

add_library(intgrl_core STATIC
  lang/source.cpp
  lang/diagnostic.cpp
  lang/card_reader.cpp
  lang/lexer.cpp
  lang/token_cursor.cpp
  lang/expr_parser.cpp
  lang/statement_parser.cpp
  lang/control_cards.cpp
  lang/array_cards.cpp
  lang/parser.cpp
  lang/run_decks.cpp
  lang/ast_util.cpp
  lang/expand_blocks.cpp
  lang/macro.cpp
  lang/sema.cpp
  lang/sort.cpp
  stdlib/intrinsics.cpp
  stdlib/blocks.cpp
  runtime/compile/compile.cpp
  runtime/eval/eval.cpp
  runtime/compile/optimize.cpp
  runtime/methods/tableau.cpp
  runtime/eval/model_state.cpp
  runtime/solve/rk.cpp
  runtime/run/timer.cpp
  runtime/common/number_format.cpp
  runtime/common/ibm_float.cpp
  runtime/output/output.cpp
  runtime/output/print_table.cpp
  runtime/run/debug_dump.cpp
  runtime/output/print_table_rows.cpp
  runtime/output/print_plot.cpp
  runtime/output/range_table.cpp
  runtime/compile/report.cpp
  runtime/output/csv_writer.cpp
  runtime/run/run.cpp
  runtime/run/run_budget.cpp
  runtime/eval/fault_check.cpp
  runtime/run/run_plan.cpp
  runtime/api/intgrl.cpp
  runtime/golden/printed_number.cpp
  runtime/golden/expected.cpp
  runtime/golden/printout_reader.cpp
  runtime/golden/csv_reader.cpp
  runtime/golden/tolerance.cpp
  runtime/golden/recorder.cpp
  runtime/golden/compare.cpp
  runtime/golden/test_case.cpp
  runtime/golden/case_runner.cpp
  runtime/golden/report.cpp
  runtime/golden/junit.cpp
)
target_include_directories(intgrl_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(intgrl_core PUBLIC fmt::fmt)

# Plots and JSON output (docs/plotting.md): PLplot draws through its cairo
# drivers (Debian libplplot-dev, plplot-driver-cairo); nlohmann-json writes
# and, in the tests, reads the JSON.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
find_package(nlohmann_json 3 REQUIRED)
target_sources(intgrl_core PRIVATE
  runtime/plot/graph_spec.cpp
  runtime/plot/plot_spec.cpp
  runtime/plot/plot_render.cpp
  runtime/plot/plot_writer.cpp
  runtime/output/json_writer.cpp
)
target_link_libraries(intgrl_core PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::PLPLOT)

# Integration methods (docs/methods.md): STIFF solves its Newton systems with
# Eigen; CVODE and CVODEADAMS are SUNDIALS CVODE (Debian libeigen3-dev,
# libsundials-dev).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
             sunnonlinsolfixedpoint)
target_sources(intgrl_core PRIVATE
  runtime/solve/methods.cpp
  runtime/solve/adams.cpp
  runtime/solve/rks.cpp
  runtime/solve/milne.cpp
  runtime/solve/stiff.cpp
  runtime/solve/cvode.cpp
  runtime/solve/memory_vars.cpp
  runtime/solve/switches.cpp
  runtime/solve/events.cpp
  runtime/run/run_loop.cpp
)
target_link_libraries(intgrl_core PRIVATE Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
                      SUNDIALS::sunnonlinsolfixedpoint)

# The JIT tier (runtime/eval/jit.h, docs/performance.md): LLVM ORC from Debian's
# llvm-14-dev, linked statically (component libraries): a binary linked to
# libLLVM-14.so spends ~70 ms at every start in the library's relocations
# and constructors, the static components ~13 ms.
# (LLVM's package configuration checks its system libraries with C.)
enable_language(C)
find_package(LLVM 14 CONFIG QUIET HINTS /usr/lib/llvm-14/lib/cmake/llvm)
if(LLVM_FOUND)
  option(INTGRL_JIT "Build the LLVM JIT tier of the evaluator" ON)
else()
  option(INTGRL_JIT "Build the LLVM JIT tier of the evaluator" OFF)
endif()
target_sources(intgrl_core PRIVATE runtime/eval/tier.cpp)
if(INTGRL_JIT)
  if(NOT LLVM_FOUND)
    message(FATAL_ERROR "INTGRL_JIT needs LLVM 14 (Debian llvm-14-dev)")
  endif()
  llvm_map_components_to_libnames(INTGRL_LLVM_LIBS orcjit native passes)
  target_sources(intgrl_core PRIVATE runtime/eval/jit.cpp runtime/eval/jit_codegen.cpp runtime/eval/jit_step.cpp)
  target_include_directories(intgrl_core SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
  target_link_libraries(intgrl_core PRIVATE ${INTGRL_LLVM_LIBS})
else()
  target_sources(intgrl_core PRIVATE runtime/eval/jit_none.cpp)
endif()

add_executable(intgrl
  runtime/cli/main.cpp
  runtime/cli/common_options.cpp
  runtime/cli/interrupt.cpp
  runtime/cli/run_command.cpp
  runtime/cli/check_command.cpp
  runtime/cli/test_command.cpp
)
target_link_libraries(intgrl PRIVATE intgrl_core CLI11::CLI11)

if(INTGRL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(INTGRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
