# SPDX-License-Identifier: MIT
# The command-line tool and the player, on the shared layer (app/).
add_executable(dactyl
  dactyl/interrupt.cpp
  dactyl/main.cpp
  dactyl/output_files.cpp
  dactyl/pose_command.cpp
  dactyl/check_command.cpp
  dactyl/confusable_command.cpp
  dactyl/export_command.cpp
  dactyl/progress_line.cpp
  dactyl/release_command.cpp
  dactyl/render_command.cpp
  dactyl/spell_command.cpp
)
target_link_libraries(dactyl PRIVATE dactyl_app dactyl_collision)
target_compile_options(dactyl PRIVATE -Wall -Wextra)
install(TARGETS dactyl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
if(NOT DACTYL_DESKTOP)
  return()
endif()

add_executable(dactyl-play play/player_main.cpp)
target_link_libraries(dactyl-play PRIVATE dactyl_app_window)
target_compile_options(dactyl-play PRIVATE -Wall -Wextra)
install(TARGETS dactyl-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
