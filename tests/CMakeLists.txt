# End-to-end tests: the solidray program on real scene files.
set(SOLIDRAY_BIN $<TARGET_FILE:solidray>)
set(IMGDIFF_BIN $<TARGET_FILE:solidray-imgdiff>)
set(TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

# image_test(NAME WIDTH HEIGHT MIN_PSNR MAX_VISIBLE_SHARE): renders tests/scenes/NAME.pov and
# compares it with tests/reference/NAME.png (rendered by POV-Ray 3.7, see tools/bless-references).
function(image_test name width height min_psnr max_visible_share)
  add_test(NAME image.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_test.sh ${SOLIDRAY_BIN} ${IMGDIFF_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.pov ${CMAKE_CURRENT_SOURCE_DIR}/reference/${name}.png
            ${TEST_OUT} ${width} ${height} ${min_psnr} ${max_visible_share})
endfunction()

# The core renderer's acceptance test: the same picture as POV-Ray 3.7 (PSNR ≥ 35 dB).
image_test(lights_and_highlights 320 240 35 0.01)
# Every primitive and CSG with cut textures, and the demo's golf ball (sphere − 332 dimples).
image_test(primitives_and_csg 320 240 35 0.01)
image_test(golf_ball 320 240 35 0.01)
# union, merge, intersection, difference, inverse, clipped_by, nested (issue: PSNR ≥ 30 dB).
image_test(csg_operations 320 240 30 0.01)

add_test(NAME cli.exit_codes_and_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR} ${TEST_OUT}/cli)
add_test(NAME render.same_bytes_for_1_and_2_threads
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${PROJECT_SOURCE_DIR}/scenes/golfball.pov
          ${TEST_OUT}/threads)
