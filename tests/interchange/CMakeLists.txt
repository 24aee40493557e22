# The interchange formats (issue 22): pure tests of the writers' bytes.
donut_add_tests(interchange_tests KIND pure SOURCES interchange_test.cpp LIBS nlohmann_json::nlohmann_json)
