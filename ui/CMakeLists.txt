# imulab_ui: Widgets and QCustomPlot on top of imulab_core.
qt_add_library(imulab_ui STATIC
  AppLog.h
  AppLog.cpp
  Theme.h
  Theme.cpp
  Translations.h
  Translations.cpp
  DisplayUnits.h
  DisplayUnits.cpp
  SettingsDialog.h
  SettingsDialog.cpp
  MainWindow.h
  MainWindow.cpp
  WelcomePage.h
  WelcomePage.cpp
  NoticeBar.h
  NoticeBar.cpp
  lab/LabDatabase.h
  lab/LabDatabase.cpp
  lab/DemoBuilder.h
  lab/DemoBuilder.cpp
  lab/DisplayNames.h
  lab/DisplayNames.cpp
  devices/SerialPortsDialog.h
  devices/SerialPortsDialog.cpp
  devices/DeviceSettings.h
  devices/DeviceSettings.cpp
  devices/DevicePanel.h
  devices/DevicePanel.cpp
  devices/StoredReplaySource.h
  devices/StoredReplaySource.cpp
  devices/Recorder.h
  devices/Recorder.cpp
  devices/RecordPanel.h
  devices/RecordPanel.cpp
  devices/BenchPage.h
  devices/BenchPage.cpp
  units/BrowserModels.h
  units/BrowserModels.cpp
  units/NotesEditor.h
  units/NotesEditor.cpp
  units/UnitsBrowser.h
  units/UnitsBrowser.cpp
  review/ReviewView.h
  review/ReviewView.cpp
  allan/AllanCurve.h
  allan/AllanJob.h
  allan/AllanJob.cpp
  allan/AllanPlot.h
  allan/AllanPlot.cpp
  allan/AllanView.h
  allan/AllanView.cpp
  allan/AllanResults.h
  allan/AllanResults.cpp
  live/LiveView.h
  live/LiveView.cpp
  calibration/DeviceProbe.h
  calibration/DeviceProbe.cpp
  calibration/SixPositionRun.h
  calibration/SixPositionRun.cpp
  calibration/PosePicture.h
  calibration/PosePicture.cpp
  calibration/PoseTile.h
  calibration/PoseTile.cpp
  calibration/LiveReadout.h
  calibration/LiveReadout.cpp
  calibration/FixtureControl.h
  calibration/FixtureControl.cpp
  calibration/SixPositionSetupPage.h
  calibration/SixPositionSetupPage.cpp
  calibration/SixPositionPositionsPage.h
  calibration/SixPositionPositionsPage.cpp
  calibration/SixPositionResultPage.h
  calibration/SixPositionResultPage.cpp
  calibration/SixPositionWizard.h
  calibration/SixPositionWizard.cpp
)
target_include_directories(imulab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imulab_ui PUBLIC imulab_core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)

# Every user-visible string of the GUI: its own, the widgets' and the core's messages it shows.
# English is the source language: its file holds only the plural forms (%n), which English needs.
# `cmake --build build --target update_translations` refreshes it after strings change.
file(GLOB_RECURSE imulab_i18n_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/app/imulab/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
     ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h)
qt_add_translations(imulab_ui TS_FILES ${PROJECT_SOURCE_DIR}/translations/imulab_en.ts
                    SOURCES ${imulab_i18n_sources}
                    LUPDATE_OPTIONS -pluralonly -no-obsolete -locations none)
