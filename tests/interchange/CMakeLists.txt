# The interchange formats (issue 22): pure tests of the writers' bytes.
donut_add_tests(interchange_tests KIND pure SOURCES interchange_test.cpp LIBS nlohmann_json::nlohmann_json)
# The normal map of every kind of net against the independent NURBS reference
# (reference/nurbs_reference.h, built with VTK).
if(TARGET donut_reference)
  donut_add_tests(interchange_nurbs_tests KIND pure SOURCES normal_map_nurbs_test.cpp
                  LIBS donut_reference nlohmann_json::nlohmann_json)
endif()
