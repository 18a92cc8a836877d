# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
find_program(XMLLINT xmllint REQUIRED)
include(GoogleTest)

# The obvious FK (glm::rotate per axis, full mat4 products): the reference the
# tests and the benchmark compare the runtime's FK with.
add_library(dactyl_test_support STATIC support/naive_forward_kinematics.cpp
  support/random_poses.cpp)
# The tests also reach the collision library's private headers (the sweep
# and the batch kernels are checked against scalar references).
target_include_directories(dactyl_test_support PUBLIC support
  ${PROJECT_SOURCE_DIR}/runtime/collision/src ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(dactyl_test_support PUBLIC dactyl_core dactyl_collision glm::glm)

# dactyl_core, one folder of tests for each of its folders.
add_executable(dactyl_runtime_tests
  runtime/analysis/confusability_tests.cpp
  runtime/german_alphabet_tests.cpp
  runtime/international_alphabet_tests.cpp
  runtime/export/bvh_export_tests.cpp
  runtime/export/gltf_alphabet_export_tests.cpp
  runtime/export/gltf_export_tests.cpp
  runtime/export/gltf_skinned_export_tests.cpp
  runtime/io/alphabet_io_tests.cpp
  runtime/io/data_paths_tests.cpp
  runtime/io/file_util_tests.cpp
  runtime/io/gesture_io_tests.cpp
  runtime/io/gltf_skin_io_tests.cpp
  runtime/io/hand_model_io_tests.cpp
  runtime/io/malformed_files_tests.cpp
  runtime/io/mesh_io_tests.cpp
  runtime/model/dof_tests.cpp
  runtime/model/forward_kinematics_tests.cpp
  runtime/model/skin_corrective_tests.cpp
  runtime/model/inverse_kinematics_tests.cpp
  runtime/model/pose_fit_tests.cpp
  runtime/motion/partial_release_tests.cpp
  runtime/motion/release_table_tests.cpp
  runtime/motion/sample_tests.cpp
  runtime/motion/speller_tests.cpp
  runtime/motion/timing_tests.cpp
  runtime/motion/word_rate_tests.cpp
)
# A failed write is provoked in a forked child with RLIMIT_FSIZE, which
# Windows has neither of: those tests are left out of the Windows build
# (scripts/cross_windows.sh counts them).
if(NOT WIN32)
  target_sources(dactyl_runtime_tests PRIVATE runtime/io/crash_safe_save_tests.cpp)
endif()
target_link_libraries(dactyl_runtime_tests PRIVATE dactyl_core
  dactyl_test_support GTest::gtest_main)
target_include_directories(dactyl_runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
target_compile_definitions(dactyl_runtime_tests PRIVATE
  DACTYL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DACTYL_XMLLINT="${XMLLINT}")
gtest_discover_tests(dactyl_runtime_tests DISCOVERY_TIMEOUT 60)

# dactyl_collision.
add_executable(dactyl_collision_tests
  collision/batch_kinematics_tests.cpp
  collision/bundled_alphabets_tests.cpp
  collision/bundled_skin_tests.cpp
  collision/collision_progress_tests.cpp
  collision/collision_tests.cpp
  collision/sweep_refinement_tests.cpp
)
target_link_libraries(dactyl_collision_tests PRIVATE dactyl_collision
  dactyl_test_support GTest::gtest_main)
target_compile_definitions(dactyl_collision_tests PRIVATE
  DACTYL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dactyl_collision_tests DISCOVERY_TIMEOUT 60)

# Everything below needs the desktop programs or their tools (the editor,
# the player, Xvfb, Node.js, Chromium, Blender), and on Windows the tools
# are Linux programs the tests start: the Windows build has the runtime's
# and the collision library's tests only.
if(NOT DACTYL_DESKTOP OR WIN32)
  return()
endif()

add_executable(dactyl_gl_tests
  gl/camera_tests.cpp
  gl/image_tests.cpp
  gl/render_golden_tests.cpp
  gl/skin_culling_tests.cpp
  gl/skinned_render_tests.cpp
  gl/video_writer_tests.cpp
)
target_link_libraries(dactyl_gl_tests PRIVATE dactyl_core dactyl_gl GIF::GIF PkgConfig::AV
  GTest::gtest_main)
target_include_directories(dactyl_gl_tests PRIVATE support)
target_compile_definitions(dactyl_gl_tests PRIVATE
  DACTYL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dactyl_gl_tests DISCOVERY_TIMEOUT 60)

add_executable(dactyl_editor_tests editor/alphabet_files_tests.cpp editor/collision_check_tests.cpp
  editor/pose_import_tests.cpp editor/pose_presets_tests.cpp editor/problem_list_tests.cpp
  editor/preview_tests.cpp editor/reference_images_tests.cpp
  editor/session_tests.cpp
  editor/history_tests.cpp editor/last_folders_tests.cpp editor/lookalike_check_tests.cpp
  editor/release_review_tests.cpp
  editor/release_tuner_tests.cpp editor/review_worker_tests.cpp)
target_link_libraries(dactyl_editor_tests PRIVATE dactyl_editor_core GTest::gtest_main)
target_include_directories(dactyl_editor_tests PRIVATE support)
target_compile_definitions(dactyl_editor_tests PRIVATE
  DACTYL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dactyl_editor_tests DISCOVERY_TIMEOUT 60)

# The shared layer (app/), without a window.
add_executable(dactyl_app_tests app/camera_mouse_tests.cpp app/framing_tests.cpp
  app/orientation_gizmo_tests.cpp
  app/viewport_pick_tests.cpp
  app/load_report_tests.cpp
  app/input_queue_tests.cpp app/options_tests.cpp app/reference_layout_tests.cpp
  app/release_stats_tests.cpp app/text_strip_tests.cpp)
target_link_libraries(dactyl_app_tests PRIVATE dactyl_app_window GTest::gtest_main)
target_include_directories(dactyl_app_tests PRIVATE support)
target_compile_definitions(dactyl_app_tests PRIVATE
  DACTYL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dactyl_app_tests DISCOVERY_TIMEOUT 60)

find_program(XVFB_RUN xvfb-run REQUIRED)
add_executable(dactyl_e2e_tests e2e/player_tests.cpp)
target_link_libraries(dactyl_e2e_tests PRIVATE dactyl_app GTest::gtest_main)
target_include_directories(dactyl_e2e_tests PRIVATE support)
target_compile_definitions(dactyl_e2e_tests PRIVATE
  DACTYL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DACTYL_PLAY="$<TARGET_FILE:dactyl-play>"
  DACTYL_EDITOR="$<TARGET_FILE:dactyl-editor>")
add_dependencies(dactyl_e2e_tests dactyl-play dactyl-editor)
gtest_discover_tests(dactyl_e2e_tests DISCOVERY_TIMEOUT 60)

# Without a display: a clear message with the reason, status 1.
add_test(NAME player_without_display
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/no_display_test.sh $<TARGET_FILE:dactyl-play>
          --alphabet ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture --frames 2 AB)
add_test(NAME editor_without_display
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/no_display_test.sh $<TARGET_FILE:dactyl-editor>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture --frames 2)

find_program(XDOTOOL xdotool REQUIRED)
# The real-input tests start several X clients one after another (the
# programs, xdotool, xmodmap). Xvfb resets itself whenever its last client
# leaves: its keymap goes back to the default and, for a moment, it refuses
# new connections ("cannot open a window: no display"). -noreset keeps one
# server state for the whole script.
set(XVFB_ARGS -a -s "-screen 0 1280x800x24 -noreset")
# The tests that drive a program through real input (xdotool) carry the
# label real_input and run one at a time. CI runs them once, in its
# sanitizer stage (scripts/sanitize.sh; .ci/run leaves them out of the
# release stage); the README's test command runs them with the rest.
# The editor through real input: SCRIPT EDITOR FIXTURE DTD [MORE...] under Xvfb.
function(add_editor_input_test name script)
  add_test(NAME ${name}
    COMMAND ${XVFB_RUN} ${XVFB_ARGS}
            ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${script}
            $<TARGET_FILE:dactyl-editor> ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture
            ${PROJECT_SOURCE_DIR}/alphabets/gesture.dtd ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS real_input)
endfunction()
add_editor_input_test(editor_edit_through_real_input editor_edit_test.sh)
add_editor_input_test(editor_release_grid_through_real_input editor_release_test.sh)
add_editor_input_test(editor_word_export_through_real_input editor_export_test.sh)
add_editor_input_test(editor_save_beside_another_program editor_disk_test.sh)
add_editor_input_test(editor_two_editors_on_one_folder editor_two_editors_test.sh)
add_editor_input_test(editor_typed_value_past_its_limit editor_limits_test.sh)
add_editor_input_test(editor_files_menu_folders editor_files_menu_test.sh)
add_editor_input_test(editor_file_chooser_browse editor_file_chooser_test.sh)
add_editor_input_test(editor_undo_keys_in_a_text_field editor_text_field_test.sh)
add_editor_input_test(editor_word_longer_than_4kb editor_long_word_test.sh)
add_editor_input_test(editor_window_and_dialog_keys editor_dialog_keys_test.sh)
add_editor_input_test(editor_hand_mesh_menu editor_hand_mesh_test.sh)
add_editor_input_test(editor_pose_by_dragging editor_pose_drag_test.sh)
add_editor_input_test(editor_alphabet_settings editor_settings_test.sh)
add_editor_input_test(editor_presets_and_paste_part editor_presets_test.sh)
add_editor_input_test(editor_word_strip_and_scrubber editor_word_scrub_test.sh)
add_editor_input_test(editor_tune_release editor_tune_release_test.sh)
add_editor_input_test(editor_two_views_and_compare editor_views_test.sh)
# The WebXR generic hand (npm, tests/js) and its mapping file.
set(WEBXR_RIGHT
    ${CMAKE_CURRENT_SOURCE_DIR}/js/node_modules/@webxr-input-profiles/assets/dist/profiles/generic-hand/right.glb)
set(WEBXR_HAND ${WEBXR_RIGHT} ${PROJECT_SOURCE_DIR}/assets/hand/webxr-generic-hand.map.json)
add_editor_input_test(editor_lookalikes editor_lookalikes_test.sh ${WEBXR_HAND})
add_editor_input_test(editor_rigged_hand_through_real_input editor_rigged_hand_test.sh ${WEBXR_HAND})
add_editor_input_test(editor_import_pose_through_real_input editor_pose_import_test.sh
                      ${CMAKE_CURRENT_SOURCE_DIR}/data/landmarks/W_world.json)
add_editor_input_test(editor_reference_image_through_real_input editor_reference_image_test.sh
                      ${CMAKE_CURRENT_SOURCE_DIR}/data/reference/letter_a.png)
add_test(NAME gif_frame_count_is_one_rule
  COMMAND ${XVFB_RUN} ${XVFB_ARGS} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/gif_frame_count_test.sh
          $<TARGET_FILE:dactyl> $<TARGET_FILE:dactyl-editor> ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture)
add_test(NAME editor_gif_export_checks_its_length
  COMMAND ${XVFB_RUN} ${XVFB_ARGS} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/editor_export_bounds_test.sh
          $<TARGET_FILE:dactyl-editor> ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture)
add_test(NAME editor_author_letters_through_real_input
  COMMAND ${XVFB_RUN} ${XVFB_ARGS}
          ${CMAKE_CURRENT_SOURCE_DIR}/e2e/editor_author_test.sh $<TARGET_FILE:dactyl-editor>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture ${PROJECT_SOURCE_DIR}/alphabets/gesture.dtd
          $<TARGET_FILE:dactyl> ${PROJECT_SOURCE_DIR}/alphabets/german)
set_tests_properties(editor_author_letters_through_real_input PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS real_input)
add_test(NAME left_hand_switched_at_run_time
  COMMAND ${XVFB_RUN} ${XVFB_ARGS}
          ${CMAKE_CURRENT_SOURCE_DIR}/e2e/left_hand_test.sh $<TARGET_FILE:dactyl-play>
          $<TARGET_FILE:dactyl-editor> ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture
          ${PROJECT_SOURCE_DIR}/alphabets/gesture.dtd)
set_tests_properties(left_hand_switched_at_run_time PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS real_input)

# Every gesture and release-table file in the repository validates against
# the DTDs.
add_test(NAME dtd_validation
  COMMAND ${CMAKE_COMMAND} -DXMLLINT=${XMLLINT} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_dtd.cmake)

# The bundled skin is its generator's output.
add_test(NAME bundled_skin_is_what_its_generator_writes
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:dactyl-hand-skin-generator>
          -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated_skin.glb
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bundled_skin_generated_test.cmake)

# The DOF-limit sheet of docs/hand-meshes.md renders from its script: both
# limits of the 19 rotational DOFs.
add_test(NAME skin_limits_sheet_renders_every_limit
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/skin_limits_sheet.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/skin_limits.png --size 96x96)
set_tests_properties(skin_limits_sheet_renders_every_limit PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote .*skin_limits.png \\([0-9]+x[0-9]+, 38 letters\\)")
add_test(NAME readme_hand_renders_eight_cells
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/readme_hand.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/readme_hand.png 120x132)
set_tests_properties(readme_hand_renders_eight_cells PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote .*readme_hand.png \\(496x272, W A Y C")

# The CLI, end to end.
set(FIXTURE ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture)
add_test(NAME cli_editor_frames_is_whole
  COMMAND dactyl-editor ${FIXTURE} --frames 1e3)
set_tests_properties(cli_editor_frames_is_whole PROPERTIES
  PASS_REGULAR_EXPRESSION "dactyl-editor: --frames takes a whole number from 1 to 1000000, not '1e3'")
# The options the three programs share are parsed before any window opens,
# with one message each (app/options.h); the editor takes its documented
# least size, 640x480 (one least side, 640, held for both and refused it).
add_test(NAME cli_editor_view_refused_before_a_window
  COMMAND dactyl-editor ${FIXTURE} --view under)
set_tests_properties(cli_editor_view_refused_before_a_window PROPERTIES
  PASS_REGULAR_EXPRESSION "dactyl-editor: --view must be viewer, signer, side or top, not 'under'")
add_test(NAME cli_player_size_refused_with_its_limits
  COMMAND dactyl-play --size 100x100 A)
set_tests_properties(cli_player_size_refused_with_its_limits PROPERTIES
  PASS_REGULAR_EXPRESSION "dactyl-play: --size must be WIDTHxHEIGHT, from 160x160 to 8192x8192, not '100x100'")
add_test(NAME editor_opens_at_its_least_size
  COMMAND ${XVFB_RUN} ${XVFB_ARGS} $<TARGET_FILE:dactyl-editor> ${FIXTURE} --size 640x480 --frames 2)
set_tests_properties(editor_opens_at_its_least_size PROPERTIES ENVIRONMENT
  "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/least-size/config;XDG_STATE_HOME=${CMAKE_CURRENT_BINARY_DIR}/least-size/state;DACTYL_RECOVERY_DIR=${CMAKE_CURRENT_BINARY_DIR}/least-size/recovery")
# One skip share for check and release suggest: the broken alphabet's B
# does not load, so A and L make 4 pairs, of which A -> L is skipped (check
# counted 9 pairs, suggest 4).
add_test(NAME cli_check_skip_share_of_loaded_letters COMMAND dactyl check
  ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_alphabet)
set_tests_properties(cli_check_skip_share_of_loaded_letters PROPERTIES
  PASS_REGULAR_EXPRESSION "release skipped in 1 of 4 pairs \\(25.0 %\\)")
add_test(NAME cli_suggest_skip_share_of_loaded_letters COMMAND dactyl release suggest
  ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_alphabet)
set_tests_properties(cli_suggest_skip_share_of_loaded_letters PROPERTIES
  PASS_REGULAR_EXPRESSION "current table: release skipped in 1 of 4 pairs \\(25.0 %\\)")
add_test(NAME cli_release_iterations_is_whole
  COMMAND dactyl release tune ${FIXTURE} A --iterations 1e3)
set_tests_properties(cli_release_iterations_is_whole PROPERTIES
  PASS_REGULAR_EXPRESSION "dactyl: --iterations takes a whole number from 1 to 1000000, not '1e3'")
add_test(NAME cli_release_tolerance_is_not_hex
  COMMAND dactyl release suggest ${FIXTURE} --tolerance 0x1)
set_tests_properties(cli_release_tolerance_is_not_hex PROPERTIES
  PASS_REGULAR_EXPRESSION "dactyl: --tolerance takes a number from 0 to 20, not '0x1'")
add_test(NAME cli_release_write_keeps_tables
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/release_write_test.sh $<TARGET_FILE:dactyl> ${FIXTURE})
add_test(NAME cli_check_fixture COMMAND dactyl check ${FIXTURE})
set_tests_properties(cli_check_fixture PROPERTIES
  PASS_REGULAR_EXPRESSION "10 of 10 letters loaded.*0 errors")
add_test(NAME cli_check_broken COMMAND dactyl check
  ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_alphabet)
set_tests_properties(cli_check_broken PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_check_broken_lists_problems COMMAND dactyl check
  ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_alphabet)
set_tests_properties(cli_check_broken_lists_problems PROPERTIES
  PASS_REGULAR_EXPRESSION "B.xml:[0-9]+: error: phase 2: missing <wrist_x>.*2 of 3 letters loaded")
add_test(NAME cli_spell_fixture COMMAND dactyl spell ${FIXTURE} "Hello!")
set_tests_properties(cli_spell_fixture PROPERTIES
  PASS_REGULAR_EXPRESSION "4  L .* doubled.*5 letters in [0-9.]+ s")
# The fixture's table skips the releases A -> B, B -> A and B -> E: ABABE
# skips four, the last letter's is played; no character is left out.
add_test(NAME cli_spell_counts_skipped_releases COMMAND dactyl spell ${FIXTURE} "ABABE")
set_tests_properties(cli_spell_counts_skipped_releases PROPERTIES
  PASS_REGULAR_EXPRESSION "5 letters in [0-9.]+ s \\([0-9.]+ letters/s\\), 1 release played, 0 partial, 4 skipped; 0 characters not spelled")
# The bundled table's partial releases: spell marks them, release suggest
# counts the three kinds and agrees with the table.
add_test(NAME cli_spell_marks_partial_releases
  COMMAND dactyl spell ${CMAKE_SOURCE_DIR}/alphabets/international "mnemonic")
set_tests_properties(cli_spell_marks_partial_releases PROPERTIES
  PASS_REGULAR_EXPRESSION "2  N .* partial  moves aside: thumb.*8 letters in [0-9.]+ s \\([0-9.]+ letters/s\\), 2 releases played, 3 partial, 3 skipped")
# The confusable pairs with their silhouettes (headless GL): M / N and the
# fists flagged, B / Y not.
add_test(NAME cli_check_confusable
  COMMAND dactyl check --confusable ${CMAKE_SOURCE_DIR}/alphabets/international)
set_tests_properties(cli_check_confusable PROPERTIES
  PASS_REGULAR_EXPRESSION "M / N: landmarks [0-9.]+ mm apart, silhouettes [0-9]+ % overlap; set apart by thumb.*A / S: landmarks.*[0-9]+ of 325 pairs look alike"
  FAIL_REGULAR_EXPRESSION "B / Y")
add_test(NAME cli_release_suggest_counts_three_kinds
  COMMAND dactyl release suggest ${CMAKE_SOURCE_DIR}/alphabets/international)
set_tests_properties(cli_release_suggest_counts_three_kinds PROPERTIES
  PASS_REGULAR_EXPRESSION "suggestion: release skipped in 269 of 676 pairs \\(39.8 %\\)\nsuggestion: partial release in [0-9]+ of 676 pairs \\([0-9.]+ %\\)\nfull release in [0-9]+ of 676 pairs \\([0-9.]+ %\\)\ntime saved over the current table: [0-9.]+ s of [0-9.]+ s over the 676 pairs.*\n0 disagreements; 0 transitions collide")
add_test(NAME cli_spell_reports_skipped COMMAND dactyl spell ${FIXTURE} "A1")
set_tests_properties(cli_spell_reports_skipped PROPERTIES
  PASS_REGULAR_EXPRESSION "skipped '1' at byte 1: not in the alphabet")
# Extensions in capitals (a file named on Windows) are taken as in small
# letters; the .gltf's buffer goes beside it.
add_test(NAME cli_extensions_in_capitals
  COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl> -DROOT=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/capitals -P ${CMAKE_CURRENT_SOURCE_DIR}/extensions_in_capitals_test.cmake)
add_test(NAME hostile_text_is_refused_clearly
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_text_test.sh $<TARGET_FILE:dactyl>)

# Crash-safe saving: the saver killed at every write, fsync and rename.
add_executable(dactyl_save_helper support/save_alphabet_helper.cpp)
target_link_libraries(dactyl_save_helper PRIVATE dactyl_core)
find_program(STRACE strace REQUIRED)
add_test(NAME save_survives_a_kill_at_every_write
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/crash_save_test.sh
          $<TARGET_FILE:dactyl_save_helper> ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture)
# The same for the editor's save of several files (editor/core AlphabetFiles).
add_executable(dactyl_editor_save_helper support/editor_save_helper.cpp)
target_link_libraries(dactyl_editor_save_helper PRIVATE dactyl_editor_core)
add_test(NAME editor_save_survives_a_kill_at_every_write
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/crash_save_test.sh
          $<TARGET_FILE:dactyl_editor_save_helper> ${CMAKE_CURRENT_SOURCE_DIR}/data/fixture)

# The glTF export against the Khronos validator and three.js in Chromium
# (Node.js and tests/js/node_modules from scripts/setup.sh test).
find_program(NODE node REQUIRED)
find_program(CHROMIUM chromium REQUIRED)
# Our FK's fingertip and a skinned vertex at three times, for three.js, and
# the rest-only skinned asset, for the validator.
add_executable(dactyl_gltf_reference support/gltf_reference_helper.cpp)
target_link_libraries(dactyl_gltf_reference PRIVATE dactyl_app)
add_test(NAME gltf_export_passes_the_khronos_validator
  COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl> -DNODE=${NODE}
          -DJS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/js -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -DREFERENCE=$<TARGET_FILE:dactyl_gltf_reference>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gltf_export_test.cmake)
add_test(NAME gltf_export_loads_in_three_js
  COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl> -DNODE=${NODE}
          -DJS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/js -DWORK=${CMAKE_CURRENT_BINARY_DIR}/three
          -DTHREE=ON -DREFERENCE=$<TARGET_FILE:dactyl_gltf_reference>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gltf_export_test.cmake)
set_tests_properties(gltf_export_loads_in_three_js PROPERTIES TIMEOUT 180
  ENVIRONMENT "CHROMIUM=${CHROMIUM}")
# The skinned export in Blender (Debian's blender, scripts/debian-packages.txt).
find_program(BLENDER blender REQUIRED)
add_test(NAME gltf_export_imports_in_blender
  COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl> -DBLENDER=${BLENDER}
          -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/blender/check_gltf.py
          -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/blender_gltf_test.cmake)
set_tests_properties(gltf_export_imports_in_blender PROPERTIES TIMEOUT 120)
# The BVH export in Blender: every joint, and fingertips against our FK.
add_executable(dactyl_fingertips support/fingertip_reference_helper.cpp)
target_link_libraries(dactyl_fingertips PRIVATE dactyl_app)
add_test(NAME bvh_export_imports_in_blender
  COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl> -DBLENDER=${BLENDER}
          -DREFERENCE=$<TARGET_FILE:dactyl_fingertips>
          -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/blender/check_bvh.py
          -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/blender_bvh_test.cmake)
set_tests_properties(bvh_export_imports_in_blender PROPERTIES TIMEOUT 120)
add_test(NAME cli_help COMMAND dactyl --help)
set_tests_properties(cli_help PROPERTIES PASS_REGULAR_EXPRESSION "check DIR.*spell DIR")
add_test(NAME cli_bad_option COMMAND dactyl spell ${FIXTURE} A --sped 2)
set_tests_properties(cli_bad_option PROPERTIES WILL_FAIL TRUE)

add_test(NAME cli_render COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl>
  -DWORK=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.cmake)
add_test(NAME cli_hand_mesh_choices COMMAND ${CMAKE_COMMAND} -DDACTYL=$<TARGET_FILE:dactyl>
  -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}
  -DWEBXR=${WEBXR_RIGHT}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/hand_mesh_cli_test.cmake)
add_test(NAME cli_pose_fit COMMAND ${CMAKE_COMMAND}
  -DDACTYL=$<TARGET_FILE:dactyl> -DFIXTURE=${FIXTURE} -DSOURCE=${PROJECT_SOURCE_DIR}
  -DXMLLINT=${XMLLINT} -DWORK=${PROJECT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/pose_fit_cli_test.cmake)
add_test(NAME cli_render_export_never_overwrite_an_alphabet COMMAND ${CMAKE_COMMAND}
  -DDACTYL=$<TARGET_FILE:dactyl> -DFIXTURE=${FIXTURE} -DWORK=${PROJECT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/output_files_cli_test.cmake)
add_test(NAME cli_export_bvh_whole_or_not_at_all COMMAND ${CMAKE_COMMAND}
  -DDACTYL=$<TARGET_FILE:dactyl> -DWORK=${PROJECT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/bvh_export_cli_test.cmake)
add_test(NAME cli_export_alphabet_refuses_clearly_and_leaves_no_file COMMAND ${CMAKE_COMMAND}
  -DDACTYL=$<TARGET_FILE:dactyl> -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/data
  -DWORK=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/export_alphabet_cli_test.cmake)
add_test(NAME cli_existing_folder_is_not_the_bundled_alphabet COMMAND ${CMAKE_COMMAND}
  -DDACTYL=$<TARGET_FILE:dactyl> -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/alphabet_name_cli_test.cmake)
# Flags take plain decimal numbers, whole where they count (no hex, inf,
# nan, spaces, fractions or overflow), with a message naming the flag; none
# of these gets as far as writing anything.
function(add_cli_refusal name pattern)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
endfunction()
set(NOWHERE ${PROJECT_BINARY_DIR}/no-such-folder)
add_cli_refusal(cli_render_fps_is_not_hex
  "dactyl: --fps takes a whole number from 1 to 120, not '0x10'"
  dactyl render international A --out ${NOWHERE}/a.png --fps 0x10)
add_cli_refusal(cli_render_fps_is_whole "dactyl: --fps takes a whole number from 1 to 120, not '12.5'"
  dactyl render international A --gif ${NOWHERE}/a.gif --fps 12.5)
add_cli_refusal(cli_render_speed_is_not_hex
  "dactyl: --speed takes a number from 0.1 to 10, not '0x1p0'"
  dactyl render international A --out ${NOWHERE}/a.png --speed 0x1p0)
add_cli_refusal(cli_render_size_does_not_overflow "dactyl: --size must be WIDTHxHEIGHT"
  dactyl render international A --out ${NOWHERE}/a.png --size 4294967312x16)
add_cli_refusal(cli_spell_speed_has_no_spaces "dactyl: --speed takes a number from 0.1 to 10, not ' 2'"
  dactyl spell ${FIXTURE} A --speed " 2")
add_cli_refusal(cli_export_fps_is_whole "dactyl: --fps takes a whole number from 1 to 240, not '1e2'"
  dactyl export international A --out ${NOWHERE}/a.glb --fps 1e2)
add_cli_refusal(cli_export_mesh_is_skin_or_segments
  "dactyl: --mesh must be skin or segments, not 'rigid'"
  dactyl export international A --out ${NOWHERE}/a.glb --mesh rigid)
add_cli_refusal(cli_play_samples_are_a_power_of_two
  "dactyl-play: --samples must be 0, 2, 4, 8 or 16, not '3'"
  dactyl-play --alphabet ${FIXTURE} --samples 3 A)
add_cli_refusal(cli_editor_samples_are_a_power_of_two
  "dactyl-editor: --samples must be 0, 2, 4, 8 or 16, not '8x'"
  dactyl-editor ${FIXTURE} --samples 8x)
add_cli_refusal(cli_play_frames_is_whole
  "dactyl-play: --frames takes a whole number from 1 to 1000000, not '1e9'"
  dactyl-play --alphabet ${FIXTURE} --frames 1e9 A)
add_cli_refusal(cli_play_speed_is_not_hex
  "dactyl-play: --speed takes a number from 0.1 to 10, not '0x1p0'"
  dactyl-play --alphabet ${FIXTURE} --speed 0x1p0 A)
add_cli_refusal(cli_render_frames_folder_must_exist "dactyl: --frames: no such folder: ${NOWHERE}"
  dactyl render international A --frames ${NOWHERE} --size 16x16)
add_test(NAME cli_output_caps_are_checked_before_rendering
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_caps_test.sh $<TARGET_FILE:dactyl> ${FIXTURE})
set_tests_properties(cli_output_caps_are_checked_before_rendering PROPERTIES TIMEOUT 600)
add_test(NAME cli_out_of_memory_is_one_line
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_memory_test.sh $<TARGET_FILE:dactyl>)
set_tests_properties(cli_out_of_memory_is_one_line PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_render_interrupted_leaves_no_temporary_gif
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_interrupt_test.sh $<TARGET_FILE:dactyl>)
# Video export against ffprobe and ffmpeg (Debian's ffmpeg).
find_program(FFPROBE ffprobe REQUIRED)
add_test(NAME cli_video_export_checked_by_ffprobe
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video_export_test.sh $<TARGET_FILE:dactyl>)
set_tests_properties(cli_video_export_checked_by_ffprobe PROPERTIES TIMEOUT 300)
# Every export onto a full tmpfs (77: no mount namespace could be made).
add_test(NAME cli_exports_onto_a_full_disk_leave_no_file
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_test.sh $<TARGET_FILE:dactyl>)
set_tests_properties(cli_exports_onto_a_full_disk_leave_no_file PROPERTIES
  TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME cli_check_international COMMAND dactyl check international)
set_tests_properties(cli_check_international PROPERTIES
  PASS_REGULAR_EXPRESSION "26 of 26 letters loaded.*release skipped in [0-9]+ of 676 pairs.*0 errors, 0 warnings")

# cmake --install puts programs, libraries, headers, the CMake package and
# the data under a prefix; the installed program finds its data there (and
# moved, and zip-style), and an outside program builds against
# find_package(Dactyl) (tests/install_consumer).
# The outside program is built as Dactyl was (its compiler and flags).
set(CONSUMER_ARGS "-DCONSUMER_CXX=${CMAKE_CXX_COMPILER}"
  "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME install_tree COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
  -DSOURCE=${PROJECT_SOURCE_DIR} -DFIXTURE=${FIXTURE} ${CONSUMER_ARGS}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_tree PROPERTIES TIMEOUT 180)
# cpack's two .debs: their files, their Depends, and the programs run from
# the packages unpacked into a temporary root.
add_test(NAME package_deb COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
  -DSOURCE=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} ${CONSUMER_ARGS}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package_deb PROPERTIES TIMEOUT 180)

if(DACTYL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Every C++ source as .clang-format says (scripts/format.sh --fix mends it).
add_test(NAME sources_are_clang_formatted
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh)

# The tests whose subject is another tool's reading of our files (the
# Khronos validator, three.js in Chromium, Blender), the install rules and
# packages, and the sources' format. The sanitizer build leaves them out
# (scripts/sanitize.sh): the code that writes those files runs under the
# sanitizers in its own unit and CLI tests.
set_tests_properties(gltf_export_passes_the_khronos_validator gltf_export_loads_in_three_js
  gltf_export_imports_in_blender bvh_export_imports_in_blender install_tree package_deb
  sources_are_clang_formatted PROPERTIES LABELS external)
