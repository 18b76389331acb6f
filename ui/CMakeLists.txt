# imulab_ui: Widgets and QCustomPlot on top of imulab_core and the reports.
add_subdirectory(report)
imulab_module(ui RECURSE KEYWORDS ROOT ${CMAKE_CURRENT_SOURCE_DIR} EXCLUDE report DEPENDS core report
              LIBS Qt6::Widgets Qt6::Network Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)

# Every user-visible string of the GUI: its own, the widgets' and the core's messages it shows.
# English is the source language: its file holds only the plural forms (%n), which English needs.
# `cmake --build build --target update_translations` refreshes it after strings change.
file(GLOB_RECURSE imulab_i18n_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/app/imulab/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
     ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h)
qt_add_translations(imulab_ui TS_FILES ${PROJECT_SOURCE_DIR}/translations/imulab_en.ts
                    SOURCES ${imulab_i18n_sources}
                    LUPDATE_OPTIONS -pluralonly -no-obsolete -locations none)

# The technician's manual and the screenshot tour's pictures it shows, inside the binary (Help ▸ User manual).
qt_add_resources(imulab_ui "manual" PREFIX "/" BASE ${PROJECT_SOURCE_DIR}/docs
                 FILES ${PROJECT_SOURCE_DIR}/docs/manual/README.md
                       ${PROJECT_SOURCE_DIR}/docs/screenshots/campaign-start.png ${PROJECT_SOURCE_DIR}/docs/screenshots/step-editor.png
                       ${PROJECT_SOURCE_DIR}/docs/screenshots/calibration-result.png ${PROJECT_SOURCE_DIR}/docs/screenshots/campaign-interrupted.png
                       ${PROJECT_SOURCE_DIR}/docs/screenshots/signal-tests-sine.png ${PROJECT_SOURCE_DIR}/docs/screenshots/vibration-tracker.png
                       ${PROJECT_SOURCE_DIR}/docs/screenshots/comparison-verdict.png ${PROJECT_SOURCE_DIR}/docs/screenshots/comparison-allan.png
                       ${PROJECT_SOURCE_DIR}/docs/screenshots/report-title.png)
