# The editor's vocabulary: its actions (editor_actions.h) and its built-in
# bindings (config/bindings.json, embedded at configure time). The input
# layer (donut_input) knows devices, bindings and actions, not these.
set(DONUT_BINDINGS_JSON ${PROJECT_SOURCE_DIR}/config/bindings.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DONUT_BINDINGS_JSON})
file(READ ${DONUT_BINDINGS_JSON} DONUT_DEFAULT_BINDINGS_JSON)
configure_file(default_bindings_json.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/editor/input/default_bindings_json.h @ONLY)

add_library(donut_editor_input STATIC editor_actions.cpp default_bindings.cpp)
target_include_directories(donut_editor_input PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(donut_editor_input PUBLIC donut_input PRIVATE donut_warnings)
