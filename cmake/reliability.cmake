# Sanitizer and fuzzing builds (docs/reliability.md).
#   -DMOMAV_SANITIZE=address,undefined   every target (libraries, CLI, tests) with those sanitizers (gcc or clang)
#   -DMOMAV_FUZZ=ON                       clang only: libraries instrumented for libFuzzer + ASan + UBSan,
#                                         and the fuzz targets of tests/fuzz (build target `fuzz_targets`)
set(MOMAV_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target, e.g. address,undefined")
option(MOMAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

if(MOMAV_SANITIZE)
  add_compile_options(-fsanitize=${MOMAV_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${MOMAV_SANITIZE} -fno-sanitize-recover=all)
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
