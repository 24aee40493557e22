# Warnings for project code only (third-party headers come in as SYSTEM).
add_library(donut_warnings INTERFACE)
target_compile_options(donut_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual>)
