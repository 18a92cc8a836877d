# SPDX-License-Identifier: MIT
add_executable(dactyl
  dactyl/args.cpp
  dactyl/interrupt.cpp
  dactyl/main.cpp
  dactyl/output_caps.cpp
  dactyl/output_files.cpp
  dactyl/check_command.cpp
  dactyl/command_data.cpp
  dactyl/export_command.cpp
  dactyl/progress_line.cpp
  dactyl/release_command.cpp
  dactyl/render_command.cpp
  dactyl/spell_command.cpp
  dactyl/text_input.cpp
)
target_link_libraries(dactyl PRIVATE dactyl_core dactyl_collision dactyl_gl)
target_compile_options(dactyl PRIVATE -Wall -Wextra)
install(TARGETS dactyl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# What both desktop programs share: the window (GLFW, GL 3.3 core, Dear
# ImGui), the playback of a text and the letter strip that shows it.
add_library(dactyl_app_window STATIC common/app_window.cpp common/input_queue.cpp dactyl/args.cpp
  dactyl/output_caps.cpp
  common/player_state.cpp common/text_strip.cpp)
target_include_directories(dactyl_app_window PUBLIC common dactyl)
target_link_libraries(dactyl_app_window PUBLIC dactyl_core dactyl_gl PkgConfig::GLFW
  PkgConfig::IMGUI PkgConfig::EPOXY dl)
target_compile_options(dactyl_app_window PRIVATE -Wall -Wextra)

add_executable(dactyl-play
  play/player_main.cpp
  dactyl/text_input.cpp
)
target_link_libraries(dactyl-play PRIVATE dactyl_core dactyl_app_window)
target_compile_options(dactyl-play PRIVATE -Wall -Wextra)
install(TARGETS dactyl-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
