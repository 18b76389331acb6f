# The core's tests, one folder per core folder.
foreach(folder units sim text io live analysis/allan analysis/calibration analysis/vibration analysis/signal analysis/comparison store
               acquisition procedure)
  add_subdirectory(${folder})
endforeach()

# The refdata suites' own lookup of $IMULAB_REFDATA (relative paths, a missing folder or file), run
# on the real suites.
imulab_add_test(tst_refdatalookup tst_refdatalookup.cpp REFDATA)
set(_refdata_suites tst_mavlinkdecoder tst_vectornavdecoder tst_xsensdecoder tst_textlinedecoder tst_allan_refdata
                    tst_calibration_refdata)
add_dependencies(tst_refdatalookup ${_refdata_suites})
target_compile_definitions(tst_refdatalookup PRIVATE
  IMULAB_SUITE_MAVLINK="$<TARGET_FILE:tst_mavlinkdecoder>" IMULAB_SUITE_VECTORNAV="$<TARGET_FILE:tst_vectornavdecoder>"
  IMULAB_SUITE_XSENS="$<TARGET_FILE:tst_xsensdecoder>" IMULAB_SUITE_TEXTLINE="$<TARGET_FILE:tst_textlinedecoder>"
  IMULAB_SUITE_ALLAN="$<TARGET_FILE:tst_allan_refdata>" IMULAB_SUITE_CALIBRATION="$<TARGET_FILE:tst_calibration_refdata>")
