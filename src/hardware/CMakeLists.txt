file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_hardware STATIC ${SOURCES})
target_link_libraries(momav_hardware PUBLIC momav_io yaml-cpp)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_hardware)
