# The Python module `momav` (pybind11): build/python/momav.<abi>.so, from
# python/*.cpp, linking the layers' static libraries (built -fPIC for it).
# Built when pybind11, the Python headers and numpy are found for the
# interpreter Python3_EXECUTABLE (default /usr/bin/python3, Debian's: the
# python3 first on PATH may be another one without numpy/pytest).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the momav module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(_momav_py_missing "")
if(NOT Python3_FOUND)
  set(_momav_py_missing "python3-dev (Python headers)")
elseif(NOT pybind11_FOUND)
  set(_momav_py_missing "pybind11-dev")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _momav_numpy OUTPUT_QUIET ERROR_QUIET)
  if(NOT _momav_numpy EQUAL 0)
    set(_momav_py_missing "python3-numpy (for ${Python3_EXECUTABLE})")
  endif()
endif()
if(_momav_py_missing)
  message(WARNING "momav Python module not built: ${_momav_py_missing} not found (bash scripts/setup.sh installs it; "
                  "-DMOMAV_PYTHON=OFF silences this)")
  return()
endif()
message(STATUS "momav Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

file(GLOB MOMAV_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(momav_python MODULE ${MOMAV_PY_SOURCES})
get_property(MOMAV_LAYER_LIBS GLOBAL PROPERTY MOMAV_LAYERS)
target_include_directories(momav_python PRIVATE ${MOMAV_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(momav_python PRIVATE ${MOMAV_LAYER_LIBS} fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(momav_python PROPERTIES OUTPUT_NAME momav LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# cmake --install: where Debian's python3 finds it (sys.path has
# /usr/local/lib/python3.X/dist-packages for the default prefix /usr/local,
# /usr/lib/python3/dist-packages for /usr).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_momav_py_dest "lib/python3/dist-packages")
else()
  set(_momav_py_dest "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
set(MOMAV_PYTHON_INSTALL_DIR "${_momav_py_dest}" CACHE STRING "install directory of the momav module (relative to the prefix)")
install(TARGETS momav_python LIBRARY DESTINATION ${MOMAV_PYTHON_INSTALL_DIR})

# The pytest suite (python/tests), one ctest per file, with the same interpreter.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _momav_pytest OUTPUT_QUIET ERROR_QUIET)
if(NOT _momav_pytest EQUAL 0)
  message(WARNING "pytest not found for ${Python3_EXECUTABLE} (python3-pytest): the Python tests are not registered")
  return()
endif()
file(GLOB MOMAV_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test_file ${MOMAV_PY_TESTS})
  get_filename_component(stem ${test_file} NAME_WE)
  add_test(NAME python.${stem}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${MOMAV_SOURCE_DIR})
  set_tests_properties(python.${stem} PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MOMAV_EXE=$<TARGET_FILE:momav>;MPLBACKEND=Agg")
endforeach()
