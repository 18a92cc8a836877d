# SPDX-License-Identifier: MIT
# dactyl_gl: the OpenGL 3.3 renderer, its camera, headless rendering (EGL,
# or a hidden GLFW window where EGL is missing) and image files, animated
# GIF and video (FFmpeg, when DACTYL_VIDEO). Used by the CLI's render
# command, the player and the editor.
add_library(dactyl_gl STATIC
  src/camera.cpp
  src/headless_context.cpp
  $<IF:$<BOOL:${DACTYL_HEADLESS_GLFW}>,src/headless_context_glfw.cpp,src/headless_context_egl.cpp>
  src/hand_renderer.cpp
  src/gif_writer.cpp
  src/image.cpp
  src/image_quad.cpp
  src/offscreen_target.cpp
  src/shader.cpp
  src/text_raster.cpp
  src/video_codec.cpp
  $<IF:$<BOOL:${DACTYL_VIDEO}>,src/video_writer.cpp,src/video_writer_none.cpp>
)
target_include_directories(dactyl_gl
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_link_libraries(dactyl_gl PUBLIC dactyl_core glm::glm
  PRIVATE PkgConfig::EPOXY PkgConfig::STB GIF::GIF)
if(DACTYL_VIDEO)
  target_link_libraries(dactyl_gl PRIVATE PkgConfig::AV)
endif()
if(DACTYL_HEADLESS_GLFW)
  target_link_libraries(dactyl_gl PRIVATE PkgConfig::GLFW)
endif()
target_compile_options(dactyl_gl PRIVATE -Wall -Wextra)
set_target_properties(dactyl_gl PROPERTIES EXPORT_NAME gl)
add_library(Dactyl::gl ALIAS dactyl_gl)
