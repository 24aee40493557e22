# DONUT_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer for every
# target (scripts/test builds build-asan with it; see docs/hardening.md).
# DONUT_FUZZ: clang only; every target is instrumented for libFuzzer coverage
# (fuzzer-no-link) plus ASan/UBSan, and fuzz/ links the fuzz targets with
# -fsanitize=fuzzer (scripts/fuzz builds build-fuzz with it).
if(DONUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DONUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DONUT_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
