# Sanitizer and fuzzing builds (docs/reliability.md).
#   -DMOMAV_SANITIZE=address,undefined   every target (libraries, CLI, tests) with those sanitizers (gcc or clang)
#   -DMOMAV_FUZZ=ON                       clang only: libraries instrumented for libFuzzer + ASan + UBSan,
#                                         and the fuzz targets of tests/fuzz (build target `fuzz_targets`)
set(MOMAV_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target, e.g. address,undefined")
option(MOMAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

if(MOMAV_SANITIZE)
  add_compile_options(-fsanitize=${MOMAV_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${MOMAV_SANITIZE} -fno-sanitize-recover=all)
  # The ~100 test sources (gtest + Eigen, instrumented) are most of this build's
  # compile time: they are compiled -O1 without debug information, which about
  # halves it; the libraries and the CLI under test keep the build type's -O2 and -g.
  file(GLOB _momav_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_LIST_DIR}/../tests/*)
  set(_momav_test_targets "")
  foreach(_d ${_momav_test_dirs})
    if(IS_DIRECTORY ${_d})
      get_filename_component(_n ${_d} NAME)
      list(APPEND _momav_test_targets test_${_n})
    endif()
  endforeach()
  add_compile_options("$<$<IN_LIST:$<TARGET_PROPERTY:NAME>,${_momav_test_targets}>:-O1;-g0>")
endif()

if(MOMAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOMAV_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Coverage instrumentation everywhere; only the fuzz targets link the libFuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# The Python tests of an AddressSanitizer build load the instrumented module into
# Debian's uninstrumented python3, which works only with the ASan runtime
# preloaded. So such a build's Python3_EXECUTABLE (python/CMakeLists.txt: the
# module's interpreter and the one ctest runs pytest with) is a wrapper,
# <build>/python3-asan, that preloads it (docs/reliability.md). Leak checks stay
# on: malloc_context_size=2 records only an allocation's direct caller, so the
# `python` entries of tests/sanitizers/lsan.supp (the interpreter's and numpy's
# own memory, kept until exit) cannot match an allocation made by momav code.
if(MOMAV_SANITIZE MATCHES "address" AND NOT MOMAV_FUZZ AND EXISTS /usr/bin/python3)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _momav_asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  # libstdc++ too: else ASan finds no __cxa_throw when it starts (python3 does not
  # link libstdc++) and the first C++ exception aborts with "CHECK failed ... real___cxa_throw".
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                  OUTPUT_VARIABLE _momav_stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  get_filename_component(_momav_stdcxx "${_momav_stdcxx}" REALPATH)
  if(IS_ABSOLUTE "${_momav_asan_rt}" AND EXISTS "${_momav_asan_rt}" AND EXISTS "${_momav_stdcxx}")
    set(_momav_py_wrapper ${CMAKE_BINARY_DIR}/python3-asan)
    file(WRITE ${_momav_py_wrapper}
"#!/bin/sh
# python3 with the ASan runtime preloaded, for the module of this -DMOMAV_SANITIZE
# build (written by cmake/reliability.cmake; docs/reliability.md).
export LD_PRELOAD=\"${_momav_asan_rt}:${_momav_stdcxx}\${LD_PRELOAD:+:\$LD_PRELOAD}\"
export ASAN_OPTIONS=\"\${ASAN_OPTIONS:+\$ASAN_OPTIONS:}malloc_context_size=2\"
export LSAN_OPTIONS=\"\${LSAN_OPTIONS:+\$LSAN_OPTIONS:}suppressions=${MOMAV_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0\"
exec /usr/bin/python3 \"\$@\"
")
    file(CHMOD ${_momav_py_wrapper} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
         WORLD_READ WORLD_EXECUTE)
    set(Python3_EXECUTABLE ${_momav_py_wrapper} CACHE FILEPATH "Python interpreter for the momav module and its tests" FORCE)
  else()
    message(WARNING "MOMAV_SANITIZE: no ASan runtime from ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so: "
                    "the Python tests will fail to load the module")
  endif()
endif()
