# Developer tools: image comparison (also used by the image tests) and the POV-Ray scripts
# (compare-povray, bless-references), which are run from the source tree.

add_executable(solidray-imgdiff imgdiff.cpp)
target_link_libraries(solidray-imgdiff PRIVATE solidray_image CLI11::CLI11 fmt::fmt)

if(SOLIDRAY_BUILD_TESTS)
  # Output and exit status (0 / 1 / 2) of solidray-imgdiff on tiny fixtures: b.png differs
  # from a.png in one channel of one pixel by 10, c.png has another size, a_alpha.png is a.png
  # with an alpha channel, one pixel's 127 (the others opaque). Each test prints
  # "rc=N" after the tool's output so that one regular expression checks both.
  set(_data ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
  function(_imgdiff_test name expected)
    add_test(NAME imgdiff.${name}
      COMMAND sh -c "\"$0\" \"$@\" 2>&1; echo rc=$?" $<TARGET_FILE:solidray-imgdiff> ${ARGN})
    set_tests_properties(imgdiff.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
  endfunction()
  _imgdiff_test(identical
    "^psnr_db=inf visible_share=0.000000 max_difference=0 mean_difference=0.0000 mean_color_difference=0.000 alpha_psnr=inf max_alpha_difference=0\nrc=0\n$"
    ${_data}/a.png ${_data}/a.png --min-psnr 99 --max-visible-share 0)
  _imgdiff_test(within_limits
    "^psnr_db=[0-9.]+ visible_share=0.250000 max_difference=10 mean_difference=[0-9.]+ mean_color_difference=[0-9.]+ alpha_psnr=inf max_alpha_difference=0\nrc=0\n$"
    ${_data}/a.png ${_data}/b.png --min-psnr 30 --max-visible-share 0.3)
  _imgdiff_test(psnr_limit_not_met "PSNR [0-9.]+ dB is below the minimum 40 dB\nrc=1\n$"
    ${_data}/a.png ${_data}/b.png --min-psnr 40)
  _imgdiff_test(share_limit_not_met "more than the allowed 0.1\nrc=1\n$"
    ${_data}/a.png ${_data}/b.png --max-visible-share 0.1)
  # Blurred comparison and the mean-colour limit: one channel of one of 4 pixels by 10 moves
  # that channel's mean by 2.5.
  _imgdiff_test(blurred_mean_limit_not_met "psnr_db=[0-9.]+ .*mean_color_difference=[0-9.]+ alpha_psnr=inf max_alpha_difference=0\n.*more than the allowed 2\nrc=1\n$"
    ${_data}/a.png ${_data}/b.png --blur 1 --max-mean-difference 2)
  # The alpha channels apart from the colours (an image without alpha counts as opaque): 128
  # in one of 4 pixels is 10·log10(255² / (128² / 4)) = 12.01 dB.
  _imgdiff_test(alpha_measured
    "^psnr_db=inf visible_share=0.000000 max_difference=0 mean_difference=0.0000 mean_color_difference=0.000 alpha_psnr=12.01 max_alpha_difference=128\nrc=0\n$"
    ${_data}/a.png ${_data}/a_alpha.png --min-psnr 99)
  _imgdiff_test(alpha_limit_not_met "alpha PSNR 12.01 dB is below the minimum 20 dB\nrc=1\n$"
    ${_data}/a.png ${_data}/a_alpha.png --min-alpha-psnr 20)
  _imgdiff_test(size_mismatch "image sizes differ: 2x2 vs 3x1\nrc=2\n$" ${_data}/a.png ${_data}/c.png)
  _imgdiff_test(missing_file "No such file or directory\nrc=2\n$" ${_data}/a.png ${_data}/missing.png)
  _imgdiff_test(bad_option "rc=2\n$" ${_data}/a.png ${_data}/b.png --threshold 300)
endif()
