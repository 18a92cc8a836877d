# SPDX-License-Identifier: MIT
# The gesture editor. core/ is the document model and its undo history (no
# ImGui); the ImGui panels and app come on top of it.
add_subdirectory(core)

add_executable(dactyl-editor
  app/browse.cpp
  app/compare_dialog.cpp
  app/hand_dialog.cpp
  app/dialogs.cpp
  app/editor_app.cpp
  app/main.cpp
  app/menus.cpp
  app/reference_images.cpp
  app/settings_dialog.cpp
  app/shortcuts.cpp
  app/word_export.cpp
  panels/alphabet_panel.cpp
  panels/gesture_panel.cpp
  panels/input_string.cpp
  panels/lookalikes_panel.cpp
  panels/phase_panel.cpp
  panels/problems_panel.cpp
  panels/reference_panel.cpp
  panels/release_panel.cpp
  panels/timeline_panel.cpp
  panels/viewport_panel.cpp
  panels/word_panel.cpp
  panels/workspace_tabs.cpp
)
target_link_libraries(dactyl-editor PRIVATE dactyl_editor_core dactyl_app_window)
target_compile_options(dactyl-editor PRIVATE -Wall -Wextra)
install(TARGETS dactyl-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
