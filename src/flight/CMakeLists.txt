# The onboard flight library: the loop, pose controller, set-points and outcome
# here; its rooms allocation/, pose_input/, operator/, telemetry/. It drives
# the hardware layer and links neither the plant models nor the simulation.
file(GLOB_RECURSE SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_flight STATIC ${SOURCES})
target_link_libraries(momav_flight PUBLIC momav_hardware momav_core momav_io Eigen3::Eigen yaml-cpp)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_flight)
# The allocator's tests check it against the analysis optimum (validate).
set_property(GLOBAL APPEND PROPERTY MOMAV_TEST_LIBS_flight momav_analysis)
# The thrust-curve map is checked against the motor files' own curves (sizing::MotorModel).
set_property(GLOBAL APPEND PROPERTY MOMAV_TEST_LIBS_flight momav_sizing)
