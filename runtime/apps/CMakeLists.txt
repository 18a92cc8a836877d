# SPDX-License-Identifier: MIT
add_executable(dactyl
  dactyl/main.cpp
  dactyl/check_command.cpp
  dactyl/spell_command.cpp
)
target_link_libraries(dactyl PRIVATE dactyl_core)
target_compile_options(dactyl PRIVATE -Wall -Wextra)
install(TARGETS dactyl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
