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

# The Python module (python/, docs/python.md; Debian's pybind11-dev and
# python3-dev). Not under the sanitizers: a sanitized extension would need
# the sanitizer runtime preloaded into the Python interpreter.
if(INTGRL_SANITIZE OR INTGRL_FUZZ)
  option(INTGRL_PYTHON "Build the Python module (python/)" OFF)
else()
  option(INTGRL_PYTHON "Build the Python module (python/)" ON)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
             sunmatrixband sunlinsolband sunnonlinsolfixedpoint)
# The lanes of a lane group are fibers (runtime/run/lane_group.h; Debian
# libboost-context-dev).
find_package(Boost 1.74 REQUIRED COMPONENTS context)
# (LLVM's package configuration checks its system libraries with C.)
enable_language(C)
find_package(LLVM 14 CONFIG QUIET HINTS /usr/lib/llvm-14/lib/cmake/llvm)
if(LLVM_FOUND)
  option(INTGRL_JIT "Build the LLVM JIT tier of the evaluator" ON)
else()
  option(INTGRL_JIT "Build the LLVM JIT tier of the evaluator" OFF)
endif()
if(INTGRL_JIT AND NOT LLVM_FOUND)
  message(FATAL_ERROR "INTGRL_JIT needs LLVM 14 (Debian llvm-14-dev)")
endif()

# The engine: one OBJECT library per subsystem folder, its sources every
# .cpp file of the folder, gathered into the static library intgrl_core
# (installed as intgrl::intgrl). Each folder is given only the third-party
# headers it may use -- LLVM in eval, Eigen and SUNDIALS in solve, PLplot in
# plot -- so that a stray include fails to build; the folders' includes of
# each other form a DAG that tests/unit/layering_test.cpp checks
# (docs/api.md draws it).
set(INTGRL_INCLUDE_DIRS
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include>)
set(INTGRL_FOLDERS)
# The sources of the optional modules (below): not in their folder's library.
set(INTGRL_JIT_SOURCES)
foreach(f jit.cpp jit_codegen.cpp jit_do_loops.cpp jit_instr.cpp jit_loops.cpp jit_pipeline.cpp jit_step.cpp
          jit_object_cache.cpp lane_codegen.cpp lane_step.cpp)
  list(APPEND INTGRL_JIT_SOURCES ${PROJECT_SOURCE_DIR}/runtime/eval/${f})
endforeach()
set(INTGRL_MODULE_SOURCES ${PROJECT_SOURCE_DIR}/runtime/plot/plplot_render.cpp ${INTGRL_JIT_SOURCES})
function(intgrl_folder name)
  set(sources)
  foreach(dir IN LISTS ARGN)
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  list(REMOVE_ITEM sources ${INTGRL_MODULE_SOURCES})
  add_library(intgrl_${name} OBJECT ${sources})
  # The Python module and the JIT's module are shared objects that link the
  # engine's objects, so those are compiled position-independent; the
  # executables still link without PIE, so that costs them no start-up
  # relocations (docs/performance.md has the measurement). No semantic
  # interposition: -fPIC must not stop GCC inlining and cloning the
  # engine's functions.
  if(INTGRL_PYTHON OR INTGRL_JIT)
    set_target_properties(intgrl_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(intgrl_${name} PRIVATE -fno-semantic-interposition)
  endif()
  target_include_directories(intgrl_${name} PUBLIC ${INTGRL_INCLUDE_DIRS})
  target_link_libraries(intgrl_${name} PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
  set(INTGRL_FOLDERS ${INTGRL_FOLDERS} intgrl_${name} PARENT_SCOPE)
endfunction()

intgrl_folder(lang lang lang/fst stdlib)
intgrl_folder(common runtime/common)
intgrl_folder(methods runtime/methods)
intgrl_folder(compile runtime/compile)
intgrl_folder(eval runtime/eval)
intgrl_folder(solve runtime/solve)
intgrl_folder(run runtime/run)
intgrl_folder(output runtime/output)
intgrl_folder(plot runtime/plot)
intgrl_folder(api runtime/api)
intgrl_folder(golden runtime/golden)
intgrl_folder(sweep runtime/sweep)
# The analysis commands (docs/analysis.md): linearize, bode, trim, graph.
intgrl_folder(analysis runtime/analysis)

# Integration methods (docs/methods.md): STIFF solves its Newton systems with
# Eigen; CVODE and CVODEADAMS are SUNDIALS CVODE (Debian libeigen3-dev,
# libsundials-dev).
target_link_libraries(intgrl_solve PRIVATE Eigen3::Eigen SUNDIALS::cvode)
# The analysis library does its linear algebra with Eigen, as its headers show.
target_link_libraries(intgrl_analysis PUBLIC Eigen3::Eigen)
# Where the optional modules are looked for (runtime/common/module_loader.h).
include(GNUInstallDirs)
set(INTGRL_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/intgrl)
set_source_files_properties(${PROJECT_SOURCE_DIR}/runtime/common/module_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "INTGRL_MODULE_INSTALL_DIR=\"${CMAKE_INSTALL_PREFIX}/${INTGRL_MODULE_INSTALL_DIR}\";INTGRL_MODULE_RELATIVE_DIR=\"../${INTGRL_MODULE_INSTALL_DIR}\"")
target_link_libraries(intgrl_run PRIVATE Boost::context)

add_library(intgrl_core STATIC)
foreach(folder IN LISTS INTGRL_FOLDERS)
  target_sources(intgrl_core PRIVATE $<TARGET_OBJECTS:${folder}>)
endforeach()
target_include_directories(intgrl_core PUBLIC ${INTGRL_INCLUDE_DIRS} $<INSTALL_INTERFACE:include>)
target_link_libraries(intgrl_core
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixband SUNDIALS::sunlinsolband
          SUNDIALS::sunnonlinsolfixedpoint Boost::context)
# The lanes' vector math (runtime/eval/vector_math.h): SLEEF (Debian
# libsleef-dev), whose functions the JIT's lane code calls.
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
target_link_libraries(intgrl_core PRIVATE PkgConfig::SLEEF)
# intgrl sweep's worker threads (runtime/sweep/sweep_runner.cpp).
find_package(Threads REQUIRED)
target_link_libraries(intgrl_core PUBLIC Threads::Threads)
# dlopen of the optional modules (runtime/common/module_loader.cpp).
target_link_libraries(intgrl_core PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(intgrl_core PROPERTIES EXPORT_NAME intgrl OUTPUT_NAME intgrl)
add_library(intgrl::intgrl ALIAS intgrl_core)

# The optional modules (runtime/common/module_loader.h), each an OBJECT
# library of its sources and a MODULE (a shared object for dlopen) built
# from them, next to the intgrl executable in the build directory: the
# executable links neither and loads each when it is first needed, so that
# a process that needs neither maps neither's libraries (docs/performance.md,
# "Start-up"). A program that links the OBJECT library itself (the tests,
# the Python module) calls it directly and loads nothing.
#
# Each module exports its entry point alone (a version script), and resolves
# everything else in the libraries it links (-z defs checks that it does;
# not under the sanitizers, whose runtime the executable provides).
include(CheckLinkerFlag)
check_linker_flag(CXX -Wl,-z,pack-relative-relocs INTGRL_LINKER_PACKS_RELOCS)
function(intgrl_module target file entry)
  # Hidden, but for the entry point, also where the objects are linked in
  # (the Python module keeps its symbols to itself).
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${target} PUBLIC ${INTGRL_INCLUDE_DIRS})
  add_library(${target}_module MODULE $<TARGET_OBJECTS:${target}>)
  set(script ${PROJECT_BINARY_DIR}/${target}.map)
  file(WRITE ${script} "{ global: ${entry}; local: *; };\n")
  target_link_options(${target}_module PRIVATE -Wl,--version-script=${script})
  if(NOT (INTGRL_SANITIZE OR INTGRL_FUZZ))
    target_link_options(${target}_module PRIVATE -Wl,-z,defs)
  endif()
  # The JIT's module carries about 105,000 relative relocations (LLVM's
  # vtables and tables of pointers), applied at every load: packed (DT_RELR,
  # glibc 2.36 and binutils 2.38, Debian 12) their table is 30 KB instead
  # of 2.5 MB, and the load about 1.5 ms of CPU shorter.
  if(INTGRL_LINKER_PACKS_RELOCS)
    target_link_options(${target}_module PRIVATE -Wl,-z,pack-relative-relocs)
  endif()
  # Only the sections the entry point reaches, and the static
  # constructors: the JIT's module is 38 MB instead of 47 MB, and its
  # load about 3 ms of CPU shorter.
  target_link_options(${target}_module PRIVATE -Wl,--gc-sections)
  set_target_properties(${target}_module PROPERTIES PREFIX "" OUTPUT_NAME ${file}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} LINK_DEPENDS ${script})
  install(TARGETS ${target}_module LIBRARY DESTINATION ${INTGRL_MODULE_INSTALL_DIR})
endfunction()

# Plots (docs/plotting.md): PLplot draws through its cairo drivers (Debian
# libplplot-dev, plplot-driver-cairo); intgrl_plot.so, loaded at the first plot.
add_library(intgrl_plplot OBJECT ${PROJECT_SOURCE_DIR}/runtime/plot/plplot_render.cpp)
target_link_libraries(intgrl_plplot PUBLIC PkgConfig::PLPLOT fmt::fmt)
intgrl_module(intgrl_plplot intgrl_plot intgrl_plot_render_v1)
target_link_libraries(intgrl_plplot_module PRIVATE PkgConfig::PLPLOT)

# The JIT tier (runtime/eval/jit.h, docs/performance.md): LLVM ORC from
# Debian's llvm-14-dev, linked statically (component libraries) into
# intgrl_jit.so, loaded at the first compile: a binary linked to
# libLLVM-14.so spends ~70 ms at every start in the library's relocations
# and constructors, the static components ~13 ms, which a process that
# never compiles no longer pays. The module links what it calls of the
# engine (the code cache, the blocks' table, ...) from intgrl_core, its
# symbols kept inside (--exclude-libs), so it depends on no symbol of the
# executable. Without LLVM, native_code.cpp interprets every phase.
if(INTGRL_JIT)
  llvm_map_components_to_libnames(INTGRL_LLVM_LIBS orcjit native ipo instcombine scalaropts vectorize)
  add_library(intgrl_jit OBJECT ${INTGRL_JIT_SOURCES})
  target_include_directories(intgrl_jit SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
  target_link_libraries(intgrl_jit PUBLIC fmt::fmt nlohmann_json::nlohmann_json ${INTGRL_LLVM_LIBS})
  intgrl_module(intgrl_jit intgrl_jit intgrl_jit_compile_v5)
  target_link_libraries(intgrl_jit_module PRIVATE intgrl_core ${INTGRL_LLVM_LIBS})
  target_link_options(intgrl_jit_module PRIVATE -Wl,--exclude-libs,ALL)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/runtime/eval/native_code.cpp PROPERTIES COMPILE_DEFINITIONS
                              INTGRL_JIT_MODULE)
endif()

# Every program of the build but the intgrl executable (the tests, the
# benchmarks, the Python module) links the modules' objects in: the tests
# and benchmarks call the JIT's insides, and none of them sits beside the
# modules to load them.
function(intgrl_link_modules target)
  target_link_libraries(${target} PRIVATE intgrl_plplot)
  if(INTGRL_JIT)
    target_link_libraries(${target} PRIVATE intgrl_jit)
  endif()
endfunction()

# The command line: every .cpp of runtime/cli, on the public interface alone.
file(GLOB INTGRL_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/cli/*.cpp)
add_executable(intgrl ${INTGRL_CLI_SOURCES})
target_link_libraries(intgrl PRIVATE intgrl_core CLI11::CLI11 Eigen3::Eigen)
add_dependencies(intgrl intgrl_plplot_module)
if(INTGRL_JIT)
  add_dependencies(intgrl intgrl_jit_module)
endif()

if(INTGRL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(INTGRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(INTGRL_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install build --prefix P: the intgrl executable, the public headers
# (P/include/intgrl), the library (P/lib/libintgrl.a) and a CMake package,
# so that another project does find_package(intgrl) and links intgrl::intgrl
# (examples/embed/). The library's own dependencies come from Debian's
# packages there too; the package configuration finds them.
include(CMakePackageConfigHelpers)
install(TARGETS intgrl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS intgrl_core EXPORT intgrlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY runtime/include/intgrl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(INTGRL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/intgrl)
install(EXPORT intgrlTargets NAMESPACE intgrl:: DESTINATION ${INTGRL_CMAKE_DIR})
set(INTGRL_PACKAGE_INIT "@PACKAGE_INIT@")  # left for configure_package_config_file
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/intgrlConfig.cmake.in @ONLY CONTENT [[
@INTGRL_PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(fmt)
find_dependency(Threads)
find_dependency(nlohmann_json 3)
find_dependency(SUNDIALS COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense sunmatrixband sunlinsolband
                sunnonlinsolfixedpoint)
find_dependency(Boost 1.74 COMPONENTS context)
find_dependency(PkgConfig)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
include("${CMAKE_CURRENT_LIST_DIR}/intgrlTargets.cmake")
]])
configure_package_config_file(${PROJECT_BINARY_DIR}/intgrlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/intgrlConfig.cmake INSTALL_DESTINATION ${INTGRL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/intgrlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/intgrlConfig.cmake ${PROJECT_BINARY_DIR}/intgrlConfigVersion.cmake
  DESTINATION ${INTGRL_CMAKE_DIR})
