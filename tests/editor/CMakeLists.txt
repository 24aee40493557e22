# The editor: pure tests of the core driven through the input layer, and
# GL tests running the real `donut` binary on replays (headless EGL, and one
# in a window under Xvfb).
donut_add_tests(editor_tests KIND pure SOURCES
  editor_mouse_test.cpp editor_keyboard_gamepad_test.cpp editor_document_test.cpp editor_autosave_test.cpp
  LIBS donut_editor)
