# stb (Debian's libstb-dev) for writing PNGs (reading is libspng's, DonutSpng.cmake).
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
add_library(donut_stb STATIC ${CMAKE_CURRENT_LIST_DIR}/stb_impl.c)
target_include_directories(donut_stb SYSTEM PUBLIC $<BUILD_INTERFACE:${STB_INCLUDE_DIR}>)
set_target_properties(donut_stb PROPERTIES EXPORT_NAME detail_stb)
