# `momav world`: the simulated drone with the boards' real firmware in real
# time, serving NatNet over UDP, its I2C devices on a local socket and the
# transmitter's SBUS bytes on a pseudo-terminal (docs/sitl.md). And the
# preload library that points an unchanged program's i2c-dev calls at it.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SOURCES EXCLUDE REGEX "i2c_world_preload\\.cpp$")
add_library(momav_world STATIC ${SOURCES})
target_link_libraries(momav_world PUBLIC momav_firmware_host momav_simulation momav_flight momav_plant momav_hardware momav_io
                      Threads::Threads)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_world)

add_library(momav_i2c_world SHARED ${CMAKE_CURRENT_SOURCE_DIR}/i2c_world_preload.cpp)
target_link_libraries(momav_i2c_world PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(momav_i2c_world PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(momav_world momav_i2c_world)
