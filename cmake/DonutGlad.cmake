# glad 2 (Debian's python3-glad) generates the GL 4.3 core loader at configure
# time. --reproducible makes it use the specification packaged with Debian, so
# no network is needed.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(DONUT_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
if(NOT EXISTS ${DONUT_GLAD_DIR}/src/gl.c)
  execute_process(
    COMMAND ${GLAD_EXECUTABLE} --reproducible --quiet --api gl:core=4.3 --extensions GL_KHR_debug
            --out-path ${DONUT_GLAD_DIR} c
    RESULT_VARIABLE glad_result OUTPUT_VARIABLE glad_out ERROR_VARIABLE glad_out)
  if(NOT glad_result EQUAL 0 OR NOT EXISTS ${DONUT_GLAD_DIR}/src/gl.c)
    message(FATAL_ERROR "glad failed to generate the GL loader:\n${glad_out}")
  endif()
endif()
add_library(donut_glad STATIC ${DONUT_GLAD_DIR}/src/gl.c)
# Installed into include/donut/ with the headers of donut::gl (cmake/DonutPackage.cmake).
target_include_directories(donut_glad SYSTEM PUBLIC $<BUILD_INTERFACE:${DONUT_GLAD_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/donut>)
set_target_properties(donut_glad PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME detail_glad)
