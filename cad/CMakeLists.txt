# The exact CAD exchange (issue 38): STEP and IGES through OpenCASCADE, built
# only where donut::occt is found (cmake/DonutOcct.cmake). donut::engine and
# donut::gl never link it; the app does, and donut-bench's occt_* rows use
# occt_surface.h. Few translation units: OCCT's headers are heavy.
add_library(donut_cad STATIC occt_surface.cpp cad_file.cpp)
target_include_directories(donut_cad PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_cad PUBLIC donut_surface donut_base donut::occt PRIVATE fmt::fmt donut_warnings)
