# Everything that talks to OpenGL: contexts, RAII wrappers, and the passes.
add_library(donut_passes STATIC
  context/egl_context.cpp context/gl_context.cpp context/window_context.cpp
  gl/buffer.cpp gl/object.cpp gl/program.cpp gl/shader_source.cpp
  gl/texture.cpp cached_layer.cpp device_tuning.cpp evaluate_pass.cpp gpu_limits.cpp offscreen_target.cpp
  overlay_pass.cpp surface_buffers.cpp surface_pass.cpp adaptive_pass.cpp)
target_include_directories(donut_passes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_passes PUBLIC donut_engine donut_glad OpenGL::EGL glfw ${CMAKE_DL_LIBS}
                      PRIVATE donut_warnings)
target_compile_definitions(donut_passes PUBLIC DONUT_DEFAULT_SHADER_DIR="${DONUT_SHADER_DIR}")
