# SPDX-License-Identifier: MIT
add_executable(dactyl
  dactyl/args.cpp
  dactyl/main.cpp
  dactyl/check_command.cpp
  dactyl/release_command.cpp
  dactyl/render_command.cpp
  dactyl/spell_command.cpp
  dactyl/text_input.cpp
)
target_link_libraries(dactyl PRIVATE dactyl_core dactyl_gl)
target_compile_options(dactyl PRIVATE -Wall -Wextra)
install(TARGETS dactyl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The window both desktop programs open (GLFW, GL 3.3 core, Dear ImGui).
add_library(dactyl_app_window STATIC common/app_window.cpp dactyl/args.cpp)
target_include_directories(dactyl_app_window PUBLIC common dactyl)
target_link_libraries(dactyl_app_window PUBLIC dactyl_gl PkgConfig::GLFW
  PkgConfig::IMGUI PkgConfig::EPOXY dl)
target_compile_options(dactyl_app_window PRIVATE -Wall -Wextra)

add_executable(dactyl-play
  play/player_main.cpp
  play/player_state.cpp
  play/text_strip.cpp
  dactyl/text_input.cpp
)
target_link_libraries(dactyl-play PRIVATE dactyl_core dactyl_app_window)
target_compile_options(dactyl-play PRIVATE -Wall -Wextra)
install(TARGETS dactyl-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
