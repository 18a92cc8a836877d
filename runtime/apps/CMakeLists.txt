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

add_executable(dactyl-play
  play/player_main.cpp
  play/player_state.cpp
  play/text_strip.cpp
  dactyl/args.cpp
  dactyl/text_input.cpp
)
target_link_libraries(dactyl-play PRIVATE dactyl_core dactyl_gl
  PkgConfig::GLFW PkgConfig::IMGUI PkgConfig::EPOXY dl)
target_compile_options(dactyl-play PRIVATE -Wall -Wextra)
install(TARGETS dactyl-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
