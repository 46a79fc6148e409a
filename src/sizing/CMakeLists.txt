file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_sizing STATIC ${SOURCES})
target_link_libraries(momav_sizing PUBLIC momav_analysis momav_core momav_io Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_sizing)
