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
  runtime/compile.cpp
  runtime/eval.cpp
  runtime/optimize.cpp
  runtime/tableau.cpp
  runtime/model_state.cpp
  runtime/rk.cpp
  runtime/timer.cpp
  runtime/number_format.cpp
  runtime/ibm_float.cpp
  runtime/output.cpp
  runtime/print_table.cpp
  runtime/debug_dump.cpp
  runtime/print_table_rows.cpp
  runtime/print_plot.cpp
  runtime/range_table.cpp
  runtime/report.cpp
  runtime/csv_writer.cpp
  runtime/run.cpp
  runtime/run_budget.cpp
  runtime/fault_check.cpp
  runtime/run_plan.cpp
  runtime/intgrl.cpp
)
target_include_directories(intgrl_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(intgrl_core PUBLIC fmt::fmt)

# Plots and JSON output (docs/plotting.md): PLplot draws through its cairo
# drivers (Debian libplplot-dev, plplot-driver-cairo); nlohmann-json writes
# and, in the tests, reads the JSON.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
find_package(nlohmann_json 3 REQUIRED)
target_sources(intgrl_core PRIVATE
  runtime/graph_spec.cpp
  runtime/plot_spec.cpp
  runtime/plot_render.cpp
  runtime/plot_writer.cpp
  runtime/json_writer.cpp
)
target_link_libraries(intgrl_core PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::PLPLOT)

# Integration methods (docs/methods.md): STIFF solves its Newton systems with
# Eigen; CVODE and CVODEADAMS are SUNDIALS CVODE (Debian libeigen3-dev,
# libsundials-dev).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
             sunnonlinsolfixedpoint)
target_sources(intgrl_core PRIVATE
  runtime/methods.cpp
  runtime/adams.cpp
  runtime/rks.cpp
  runtime/milne.cpp
  runtime/stiff.cpp
  runtime/cvode.cpp
  runtime/memory_vars.cpp
  runtime/switches.cpp
  runtime/events.cpp
  runtime/run_loop.cpp
)
target_link_libraries(intgrl_core PRIVATE Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
                      SUNDIALS::sunnonlinsolfixedpoint)

# The JIT tier (runtime/jit.h, docs/performance.md): LLVM ORC from Debian's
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
target_sources(intgrl_core PRIVATE runtime/tier.cpp)
if(INTGRL_JIT)
  if(NOT LLVM_FOUND)
    message(FATAL_ERROR "INTGRL_JIT needs LLVM 14 (Debian llvm-14-dev)")
  endif()
  llvm_map_components_to_libnames(INTGRL_LLVM_LIBS orcjit native passes)
  target_sources(intgrl_core PRIVATE runtime/jit.cpp runtime/jit_codegen.cpp runtime/jit_step.cpp)
  target_include_directories(intgrl_core SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
  target_link_libraries(intgrl_core PRIVATE ${INTGRL_LLVM_LIBS})
else()
  target_sources(intgrl_core PRIVATE runtime/jit_none.cpp)
endif()

add_executable(intgrl runtime/main.cpp)
target_link_libraries(intgrl PRIVATE intgrl_core CLI11::CLI11)

if(INTGRL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(INTGRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
