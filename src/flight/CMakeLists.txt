file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_flight STATIC ${SOURCES})
target_link_libraries(momav_flight PUBLIC momav_core momav_io Eigen3::Eigen yaml-cpp)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_flight)
# The flight loop drives the hardware layer and flies the simulator.
target_link_libraries(momav_flight PUBLIC momav_hardware momav_sim)
