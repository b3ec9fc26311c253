# Tests: GoogleTest unit, numeric and golden tests, all run by ctest.
find_package(GTest REQUIRED)
# The JUnit report of `intgrl test` is read back with expat (Debian libexpat1-dev).
find_package(EXPAT REQUIRED)
include(GoogleTest)

add_library(intgrl_reference STATIC reference/gimbal_reference.cpp reference/cabo_weather.cpp
            reference/sucros1_reference.cpp reference/maize_reference.cpp)
target_include_directories(intgrl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reference)

# One test executable for the units (unit/) and the command line (cli/: the
# tests that run the intgrl executable as a user does, tests/support/process.h).
file(GLOB INTGRL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
# The build's paths are compiled into support/paths.cpp alone, so that the
# other test sources do not depend on where the checkout is.
add_library(intgrl_test_paths STATIC support/paths.cpp)
target_include_directories(intgrl_test_paths PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(intgrl_test_paths PRIVATE
  INTGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INTGRL_BINARY="$<TARGET_FILE:intgrl>")

add_executable(intgrl_tests ${INTGRL_TEST_SOURCES})
target_link_libraries(intgrl_tests PRIVATE intgrl_core intgrl_reference intgrl_test_paths EXPAT::EXPAT GTest::gtest_main Eigen3::Eigen)
# The PLplot renderer and the JIT linked in (the intgrl executable loads them as modules).
intgrl_link_modules(intgrl_tests)
add_dependencies(intgrl_tests intgrl)
# Under the sanitizers, the leaks of the font and driver caches of the
# libraries PLplot draws with are not intgrl's (sanitizer/lsan.supp says
# which); the tests' child intgrl processes inherit the setting.
set(INTGRL_TEST_PROPERTIES "")
if(INTGRL_SANITIZE OR INTGRL_FUZZ)
  set(INTGRL_TEST_PROPERTIES PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
endif()
gtest_discover_tests(intgrl_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     ${INTGRL_TEST_PROPERTIES})

# Golden cases (docs/golden.md): every folder of tests/golden is one ctest,
# `intgrl test` on it, which finds its cases (NAME.csmp beside NAME.out or
# NAME.csv). --atol 1e-12 keeps the old comparer's allowance for rounding
# noise around zero (THCOM = SIN(2*PI) prints 6.4622E-16 here, maybe -3E-16
# with another libm); it is far below any printed digit.
file(GLOB INTGRL_GOLDEN_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*)
foreach(folder ${INTGRL_GOLDEN_FOLDERS})
  if(IS_DIRECTORY ${folder})
    get_filename_component(feature ${folder} NAME)
    add_test(NAME golden.${feature} COMMAND intgrl test --quiet --atol 1e-12 tests/golden/${feature}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    if(INTGRL_TEST_PROPERTIES)
      set_tests_properties(golden.${feature} ${INTGRL_TEST_PROPERTIES})
    endif()
  endif()
endforeach()
# intgrl sweep on a real single-node Slurm (tests/cluster/slurm_test.sh):
# skipped (exit 77) where Slurm is not installed or its daemons cannot
# start; not run again under the sanitizers, whose build it would only
# repeat at a slower pace.
if(NOT INTGRL_SANITIZE AND NOT INTGRL_FUZZ)
  add_test(NAME cluster.slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:intgrl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 RUN_SERIAL TRUE)
endif()

if(INTGRL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# No heap allocation per step: its own executable, because it replaces the
# global operator new with a counting one.
add_executable(intgrl_alloc_test alloc/alloc_test.cpp)
target_link_libraries(intgrl_alloc_test PRIVATE intgrl_core GTest::gtest_main)
intgrl_link_modules(intgrl_alloc_test)
target_compile_definitions(intgrl_alloc_test PRIVATE INTGRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME alloc_test COMMAND intgrl_alloc_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(INTGRL_TEST_PROPERTIES)
  set_tests_properties(alloc_test ${INTGRL_TEST_PROPERTIES})
endif()

# The library built against as an installed package (examples/embed,
# docs/api.md): install into a temporary prefix, build the example, run it.
# Not in the sanitizer builds, whose library needs the sanitizers' runtime
# linked into the example too.
if(NOT (INTGRL_SANITIZE OR INTGRL_FUZZ))
  add_test(NAME embed_example
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/embed_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(embed_example PROPERTIES TIMEOUT 600)
endif()
