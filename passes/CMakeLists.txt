# Everything that talks to OpenGL: contexts, RAII wrappers, and the passes.
# Installed as donut::gl (cmake/DonutPackage.cmake); the shaders it loads are
# found at run time (app/data_dirs.h), none is compiled in.
add_library(donut_passes STATIC
  context/egl_context.cpp context/gl_context.cpp context/window_context.cpp
  gl/buffer.cpp gl/object.cpp gl/program.cpp gl/shader_source.cpp
  gl/texture.cpp cached_layer.cpp device_tuning.cpp evaluate_pass.cpp gpu_limits.cpp offscreen_target.cpp
  overlay_pass.cpp surface_buffers.cpp surface_pass.cpp adaptive_pass.cpp analysis_pass.cpp)
add_library(donut::gl ALIAS donut_passes)
set_target_properties(donut_passes PROPERTIES EXPORT_NAME gl)
donut_public_includes(donut_passes)
target_link_libraries(donut_passes PUBLIC donut_engine donut_glad OpenGL::EGL glfw ${CMAKE_DL_LIBS})
donut_private_warnings(donut_passes)
