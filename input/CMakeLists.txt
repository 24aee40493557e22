# The input layer. donut_input (installed as donut::input) is the pure core (snapshots + time -> actions,
# bindings, traces, the event timeline, keyboard routing, legend; no GLFW or
# GL); donut_input_glfw is the thin GLFW adapter (callbacks -> events).

# The built-in defaults are config/bindings.json, embedded at configure time.
set(DONUT_BINDINGS_JSON ${PROJECT_SOURCE_DIR}/config/bindings.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DONUT_BINDINGS_JSON})
file(READ ${DONUT_BINDINGS_JSON} DONUT_DEFAULT_BINDINGS_JSON)
configure_file(default_bindings_json.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/input/default_bindings_json.h @ONLY)

add_library(donut_input STATIC
  action.cpp bindings.cpp bindings_file.cpp controls.cpp default_bindings.cpp editor_actions.cpp
  gamepad_normalize.cpp input_path.cpp input_system.cpp input_timeline.cpp keyboard_router.cpp legend.cpp modifiers.cpp trace_format.cpp
  trace_player.cpp trace_recorder.cpp triggers.cpp)
add_library(donut::input ALIAS donut_input)
set_target_properties(donut_input PROPERTIES EXPORT_NAME input)
donut_public_includes(donut_input)
target_include_directories(donut_input PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(donut_input PUBLIC donut_engine glm::glm
                      PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
donut_private_warnings(donut_input)

add_library(donut_input_glfw STATIC glfw/glfw_backend.cpp glfw/glfw_keys.cpp)
target_include_directories(donut_input_glfw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_input_glfw PUBLIC donut_input glfw PRIVATE fmt::fmt donut_warnings)
