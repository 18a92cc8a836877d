# SPDX-License-Identifier: MIT
# dactyl_gl: the OpenGL 3.3 renderer, its camera, headless EGL rendering and
# image files. Used by the CLI's render command, the player and the editor.
add_library(dactyl_gl STATIC
  src/camera.cpp
  src/headless_context.cpp
  src/hand_renderer.cpp
  src/gif_writer.cpp
  src/image.cpp
  src/image_quad.cpp
  src/offscreen_target.cpp
  src/shader.cpp
  src/text_raster.cpp
)
target_include_directories(dactyl_gl PUBLIC include PRIVATE src)
target_link_libraries(dactyl_gl PUBLIC dactyl_core glm::glm
  PRIVATE PkgConfig::EPOXY PkgConfig::STB GIF::GIF)
target_compile_options(dactyl_gl PRIVATE -Wall -Wextra)
