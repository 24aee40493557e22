# OpenCASCADE (Debian's libocct-*-dev 7.6), an optional component: the exact
# CAD exchange (STEP, IGES: cad/) and donut-bench's occt_* rows. donut::engine
# and donut::gl never depend on it. Found: DONUT_HAVE_OCCT is ON and
# donut::occt carries the toolkits donut uses and their headers (as SYSTEM
# headers: OCCT's own warnings are not donut's). Absent: the commands that
# need it say in one line what to install.
set(DONUT_HAVE_OCCT OFF)
if(DONUT_WITH_OCCT)
  find_package(OpenCASCADE CONFIG QUIET)
  if(OpenCASCADE_FOUND)
    message(STATUS "donut: OpenCASCADE ${OpenCASCADE_VERSION} found: building STEP / IGES exchange and the occt_* bench rows")
    set(DONUT_HAVE_OCCT ON)
    add_library(donut_occt INTERFACE)
    add_library(donut::occt ALIAS donut_occt)
    target_include_directories(donut_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
    # Geometry (Geom, BSplCLib), topology (BRep), meshing (BRepMesh), healing
    # and the STEP / IGES translators.
    target_link_libraries(donut_occt INTERFACE
      TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo TKPrim TKShHealing
      TKMesh TKBO TKXSBase TKSTEPBase TKSTEPAttr TKSTEP209 TKSTEP TKIGES)
  elseif(DONUT_REQUIRE_OCCT)
    message(FATAL_ERROR "donut: OpenCASCADE not found (install libocct-data-exchange-dev libocct-modeling-algorithms-dev, scripts/setup does): STEP / IGES exchange is required here")
  else()
    message(WARNING "donut: OpenCASCADE not found (install libocct-data-exchange-dev libocct-modeling-algorithms-dev): STEP / IGES exchange and the occt_* bench rows are left out")
  endif()
endif()
