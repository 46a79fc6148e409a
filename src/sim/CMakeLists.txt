file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_sim STATIC ${SOURCES})
target_link_libraries(momav_sim PUBLIC momav_hardware momav_sizing momav_core momav_io Eigen3::Eigen NLopt::nlopt)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_sim)
