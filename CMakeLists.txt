cmake_minimum_required(VERSION 3.22)
project(momav VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Every dependency is a Debian 12 package; docs/dependencies.md says why each is here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# The Python module (python/CMakeLists.txt) links the layers' static
# libraries into a shared object, so everything is compiled position-independent.
option(MOMAV_PYTHON "build the Python module momav (pybind11) when its packages are found" ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(MOMAV_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# The real drone's board firmware (Arduino sketches, GPL-3.0), compiled from
# there for the host (src/firmware_host, docs/sitl.md); never copied in.
set(_momav_fw_default "")
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference/seed-firmware/mcu_esc/mcu_esc.ino")
  get_filename_component(_momav_fw_default "${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference/seed-firmware" ABSOLUTE)
endif()
set(MOMAV_FIRMWARE_DIR "${_momav_fw_default}" CACHE PATH "seed-firmware folder (mcu_esc/, mcu_servo/); empty: none")
include(cmake/reliability.cmake)  # MOMAV_SANITIZE, MOMAV_FUZZ
add_subdirectory(src)

enable_testing()
add_subdirectory(tests)
add_subdirectory(tests/fuzz)  # fuzz targets, and the ctest that runs them briefly
if(MOMAV_PYTHON)
  add_subdirectory(python)
endif()

# A probe that shows why Ipopt calls are serialized (docs/efficiency.md); not run by ctest.
add_executable(ipopt_thread_probe EXCLUDE_FROM_ALL bench/ipopt_thread_probe.cpp)
target_link_libraries(ipopt_thread_probe PRIVATE PkgConfig::IPOPT Threads::Threads)
