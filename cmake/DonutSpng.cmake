# libspng (Debian's libspng-dev) decodes every PNG the program reads: it is
# made for untrusted files and fuzzed upstream (OSS-Fuzz). stb stays for
# writing PNGs only (DonutStb.cmake).
find_path(SPNG_INCLUDE_DIR spng.h REQUIRED)
find_library(SPNG_LIBRARY spng REQUIRED)
add_library(donut_spng INTERFACE)
target_include_directories(donut_spng SYSTEM INTERFACE $<BUILD_INTERFACE:${SPNG_INCLUDE_DIR}>)
set_target_properties(donut_spng PROPERTIES EXPORT_NAME detail_spng)
target_link_libraries(donut_spng INTERFACE ${SPNG_LIBRARY})
