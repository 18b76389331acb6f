# The two composition roots: the bench GUI and the batch command-line tool (one Command class per
# `imulab-cli` command, each in its own pair of files under cli/).
imulab_program(imulab FOLDER imulab DEPENDS ui core)
# imulab-cli's `report` hands over to imulab-report (the same commands, with the report module,
# Widgets and QCustomPlot), so no other command loads the GUI libraries at start.
imulab_program(imulab-cli FOLDER cli DEPENDS core EXCLUDE ReportRun.cpp)
imulab_program(imulab-report FOLDER cli DEPENDS core report EXCLUDE ReportLaunch.cpp)
foreach(t imulab-cli imulab-report)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${t} PRIVATE QT_NO_KEYWORDS)
endforeach()
add_dependencies(imulab-cli imulab-report)
