# The Python module (docs/python.md): the package folder intgrl/ under
# build/python/, with the compiled extension _intgrl and the pure-Python
# parts, so that PYTHONPATH=build/python python3 -c "import intgrl" works.
#
# Built for Debian's /usr/bin/python3 by default (its numpy, pandas, pytest
# and dask are the Debian packages' python3-*; a pyenv or venv python3 on
# the PATH does not see them); -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(INTGRL_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/intgrl)
file(GLOB INTGRL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_intgrl MODULE ${INTGRL_PYTHON_SOURCES})
# The PLplot renderer and the JIT linked in, not loaded as the executable
# loads them: the extension would have to find the modules beside itself.
target_link_libraries(_intgrl PRIVATE intgrl_core)
intgrl_link_modules(_intgrl)
# The static libraries' symbols (intgrl's, LLVM's) stay inside the module,
# so that another extension with its own LLVM (numba's llvmlite) does not
# bind to them.
target_link_options(_intgrl PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(_intgrl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${INTGRL_PYTHON_PACKAGE_DIR})

# The pure-Python parts, copied beside the extension (configure_file makes
# an edit re-run the copy at the next build).
file(GLOB INTGRL_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/intgrl/*.py)
foreach(f IN LISTS INTGRL_PYTHON_FILES)
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${INTGRL_PYTHON_PACKAGE_DIR}/${n} COPYONLY)
endforeach()

# cmake --install build --prefix P puts the package in P's Python path,
# P/lib/pythonX.Y/site-packages (Python's posix_prefix layout); for a
# Debian /usr/local install, -DINTGRL_PYTHON_INSTALL_DIR=lib/python3/dist-packages.
set(INTGRL_PYTHON_INSTALL_DIR
  lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
  CACHE STRING "Where cmake --install puts the intgrl package, relative to the prefix")
install(TARGETS _intgrl LIBRARY DESTINATION ${INTGRL_PYTHON_INSTALL_DIR}/intgrl COMPONENT python)
install(FILES ${INTGRL_PYTHON_FILES} DESTINATION ${INTGRL_PYTHON_INSTALL_DIR}/intgrl COMPONENT python)

# The pytest suite (tests/python), one ctest per file, with Debian's pytest
# for the same interpreter.
if(INTGRL_BUILD_TESTS)
  file(GLOB INTGRL_PYTHON_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(t IN LISTS INTGRL_PYTHON_TESTS)
    get_filename_component(n ${t} NAME_WE)
    add_test(NAME python.${n} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${n} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;INTGRL_BUILD_DIR=${PROJECT_BINARY_DIR};INTGRL_BINARY=$<TARGET_FILE:intgrl>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endforeach()
  # It times two runs on two threads against one: with another test on the
  # other core (ctest -j2) it sees no parallelism and fails.
  set_tests_properties(python.test_threads PROPERTIES RUN_SERIAL TRUE)
endif()
