# One Qt Test executable per class or feature, mirroring the source tree, all registered with CTest.
# Core tests need no display; GUI tests run on the offscreen platform. Settings and data go to a
# per-test scratch home so a run never touches the developer's own configuration.
set(IMULAB_TEST_HOME ${CMAKE_BINARY_DIR}/test-home)

function(imulab_add_test name source)
  cmake_parse_arguments(T "GUI;REFDATA" "" "LIBS;LABELS" ${ARGN})
  qt_add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE imulab_core Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}) # TestSupport.h, RefDataTestMain.h
  target_compile_definitions(${name} PRIVATE IMULAB_CLI_PATH="$<TARGET_FILE:imulab-cli>"
                                             IMULAB_GUI_PATH="$<TARGET_FILE:imulab>"
                                             IMULAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set(env "XDG_CONFIG_HOME=${IMULAB_TEST_HOME}/${name}/config" "XDG_DATA_HOME=${IMULAB_TEST_HOME}/${name}/data")
  if(T_GUI)
    list(APPEND env "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" LABELS "${T_LABELS}")
  if(T_REFDATA)
    # Reads $IMULAB_REFDATA; without it the test exits 77 and CTest reports it as Skipped.
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "refdata;${T_LABELS}")
  endif()
endfunction()

imulab_add_test(tst_duration core/units/tst_duration.cpp)
imulab_add_test(tst_gravity core/units/tst_gravity.cpp)
imulab_add_test(tst_virtualimu core/sim/tst_virtualimu.cpp)
imulab_add_test(tst_channelnoise core/sim/tst_channelnoise.cpp)
imulab_add_test(tst_modeloverrides core/sim/tst_modeloverrides.cpp)
imulab_add_test(tst_csvsamplewriter core/io/tst_csvsamplewriter.cpp)
imulab_add_test(tst_texttable core/io/tst_texttable.cpp)
imulab_add_test(tst_numbers core/text/tst_numbers.cpp)
imulab_add_test(tst_cli app/tst_cli.cpp)
add_dependencies(tst_cli imulab-cli)
imulab_add_test(tst_cli_checks app/tst_cli_checks.cpp)
add_dependencies(tst_cli_checks imulab-cli)
imulab_add_test(tst_mainwindow ui/tst_mainwindow.cpp GUI LIBS imulab_ui)
add_dependencies(tst_mainwindow imulab)
imulab_add_test(tst_allanview ui/tst_allanview.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_liveview ui/tst_liveview.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_sixpositionwizard ui/tst_sixpositionwizard.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_sixpositiondevice ui/tst_sixpositiondevice.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_deviceprobe ui/tst_deviceprobe.cpp LIBS imulab_ui)
imulab_add_test(tst_recorder ui/tst_recorder.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_translations ui/tst_translations.cpp LIBS imulab_ui)
imulab_add_test(tst_settingsdialog ui/tst_settingsdialog.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_livebuffer core/live/tst_livebuffer.cpp)
imulab_add_test(tst_labdatabase ui/tst_labdatabase.cpp GUI LIBS imulab_ui)
add_dependencies(tst_labdatabase imulab)
imulab_add_test(tst_devicepanel ui/tst_devicepanel.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_unitsbrowser ui/tst_unitsbrowser.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_reviewview ui/tst_reviewview.cpp GUI LIBS imulab_ui)
imulab_add_test(tst_firstwindow ui/tst_firstwindow.cpp GUI LIBS imulab_ui)

# Capabilities that grow in their own folders register their tests there.
include(core/analysis/allan/tests.cmake OPTIONAL)
include(core/analysis/calibration/tests.cmake OPTIONAL)
include(core/store/tests.cmake OPTIONAL)
include(core/io/tests.cmake OPTIONAL)

add_subdirectory(bench)
add_subdirectory(screenshots)

# The refdata suites' own lookup of $IMULAB_REFDATA (relative paths, a missing folder or file), run
# on the real suites.
imulab_add_test(tst_refdatalookup core/tst_refdatalookup.cpp REFDATA)
set(_refdata_suites tst_mavlinkdecoder tst_vectornavdecoder tst_xsensdecoder tst_textlinedecoder tst_allan_refdata
                    tst_calibration_refdata)
add_dependencies(tst_refdatalookup ${_refdata_suites})
target_compile_definitions(tst_refdatalookup PRIVATE
  IMULAB_SUITE_MAVLINK="$<TARGET_FILE:tst_mavlinkdecoder>" IMULAB_SUITE_VECTORNAV="$<TARGET_FILE:tst_vectornavdecoder>"
  IMULAB_SUITE_XSENS="$<TARGET_FILE:tst_xsensdecoder>" IMULAB_SUITE_TEXTLINE="$<TARGET_FILE:tst_textlinedecoder>"
  IMULAB_SUITE_ALLAN="$<TARGET_FILE:tst_allan_refdata>" IMULAB_SUITE_CALIBRATION="$<TARGET_FILE:tst_calibration_refdata>")
