# SPDX-License-Identifier: MIT
# What the three programs (dactyl, dactyl-play, dactyl-editor) share.
#
# dactyl_app, without a window: the command-line options and their one
# number parser, loading with one reporting policy, the text to spell, the
# hand's extent and framing, the offscreen pose renderer, the export frame
# rule and output caps, the release statistics, the playback of a text and
# the letter strip's layout (drawn by ImGui in the windows, into exported
# frames here).
add_library(dactyl_app STATIC
  src/framing.cpp
  src/load_report.cpp
  src/options.cpp
  src/output_caps.cpp
  src/player_state.cpp
  src/pose_renderer.cpp
  src/reference_image_cache.cpp
  src/reference_layout.cpp
  src/release_stats.cpp
  src/silhouettes.cpp
  src/strip_image.cpp
  src/text_strip_layout.cpp
  src/viewport_pick.cpp
  src/text_input.cpp
)
target_include_directories(dactyl_app PUBLIC include)
target_link_libraries(dactyl_app PUBLIC dactyl_core dactyl_collision dactyl_gl)
target_compile_options(dactyl_app PRIVATE -Wall -Wextra)
if(NOT DACTYL_DESKTOP)
  return()
endif()

# dactyl_app_window, the desktop programs' window: GLFW with a GL 3.3 core
# context and Dear ImGui, input in order however slow the frame, the
# camera's mouse, the letter strip, the desktop's file chooser (GTK 3,
# kept out of the headers).
add_library(dactyl_app_window STATIC
  src/window/app_window.cpp
  src/window/camera_mouse.cpp
  $<IF:$<BOOL:${DACTYL_GTK}>,src/window/file_chooser.cpp,src/window/file_chooser_none.cpp>
  src/window/frame_beacon.cpp
  src/window/input_queue.cpp
  src/window/orientation_gizmo.cpp
  src/window/text_strip.cpp
)
target_include_directories(dactyl_app_window PUBLIC include)
target_link_libraries(dactyl_app_window PUBLIC dactyl_app PkgConfig::GLFW
  PkgConfig::IMGUI PkgConfig::EPOXY ${CMAKE_DL_LIBS})
if(DACTYL_GTK)
  target_link_libraries(dactyl_app_window PRIVATE PkgConfig::GTK3)
endif()
target_compile_options(dactyl_app_window PRIVATE -Wall -Wextra)
