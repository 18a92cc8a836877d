# SPDX-License-Identifier: MIT
# dactyl_collision: the hand's capsules and their contacts, the batch
# kinematics, the swept check of a transition, the whole alphabet's release
# suggestion and the tuning of the capsules' radii (docs/collisions.md).
# Public: collision.h, alphabet_collisions.h, release_tuning.h; the sweep
# and the batch kernels are private (src/).
add_library(dactyl_collision STATIC
  src/alphabet_collisions.cpp
  src/batch_kinematics.cpp
  src/collision.cpp
  src/partial_search.cpp
  src/release_tuning.cpp
  src/skin_fit.cpp
  src/transition_sweep.cpp
)
target_include_directories(dactyl_collision
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(dactyl_collision PUBLIC dactyl_core)
target_compile_options(dactyl_collision PRIVATE -Wall -Wextra)
set_target_properties(dactyl_collision PROPERTIES EXPORT_NAME collision)
add_library(Dactyl::collision ALIAS dactyl_collision)
# The batch kernels' square roots become one vector instruction when they
# need not set errno (their arguments are never negative).
set_source_files_properties(src/batch_kinematics.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi")

# Writes assets/hand/skin.glb from assets/hand/hand.json and the collision
# capsules (docs/hand-meshes.md). A developer tool: not installed.
add_executable(dactyl-hand-skin-generator
  ${PROJECT_SOURCE_DIR}/assets/hand/generator/hand_skin_generator.cpp)
target_link_libraries(dactyl-hand-skin-generator PRIVATE dactyl_collision dactyl_core)
target_compile_options(dactyl-hand-skin-generator PRIVATE -Wall -Wextra)
