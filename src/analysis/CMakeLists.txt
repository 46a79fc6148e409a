file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momav_analysis STATIC ${SOURCES})
# NLopt for the worst-case orientation search; CGAL (exact dD hull) for the
# hull of attainable wrench sets (attainable_hull_cgal.cpp only).
find_package(CGAL REQUIRED)
target_link_libraries(momav_analysis PUBLIC momav_core momav_io PRIVATE NLopt::nlopt CGAL::CGAL)
set_property(GLOBAL APPEND PROPERTY MOMAV_LAYERS momav_analysis)
