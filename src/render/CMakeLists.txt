# Figures: cairo 2D plots (heat maps, sphere views, composite figures) and
# OSMesa headless 3D renders of airframes.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_render STATIC ${SOURCES})
target_link_libraries(momav_render PUBLIC momav_analysis momav_core momav_io PkgConfig::CAIRO PkgConfig::OSMESA PkgConfig::GLU)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_render)
