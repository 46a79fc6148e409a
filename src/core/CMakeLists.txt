file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_core STATIC ${SOURCES})
target_link_libraries(momav_core PUBLIC momav_io Eigen3::Eigen PkgConfig::IPOPT yaml-cpp)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_core)
