# SPDX-License-Identifier: MIT
# dactyl_editor_core: the editor's document, commands and undo history,
# the session (open, save, recovery, recent folders), the file dialogs'
# last folders and the preview playback. Never includes imgui.h; tested without a window.
add_library(dactyl_editor_core STATIC
  src/alphabet_files.cpp
  src/collision_check.cpp
  src/text_diff.cpp
  src/commands.cpp
  src/document.cpp
  src/editor_state.cpp
  src/history.cpp
  src/last_folders.cpp
  src/lookalike_check.cpp
  src/pose_import.cpp
  src/pose_presets.cpp
  src/problem_list.cpp
  src/recovery.cpp
  src/release_review.cpp
  src/release_tuner.cpp
  src/review_worker.cpp
  src/preview.cpp
  src/session.cpp
  src/user_paths.cpp
)
target_include_directories(dactyl_editor_core PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(dactyl_editor_core PUBLIC dactyl_app Threads::Threads)
target_compile_options(dactyl_editor_core PRIVATE -Wall -Wextra)
