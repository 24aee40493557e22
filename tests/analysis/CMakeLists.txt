# Surface analysis (issue 37, docs/analysis.md): the GPU's curvature against
# engine/surface/curvature.h on the CPU.
if(TARGET donut_passes)
  donut_add_tests(analysis_gl_tests KIND gl SOURCES analysis_pass_test.cpp analysis_render_test.cpp analysis_edit_test.cpp
                  LIBS donut_passes donut_render)
endif()
donut_add_tests(analysis_tests KIND pure SOURCES analysis_style_test.cpp LIBS donut_render)
