# imulab_report: the PDF reports (campaign, single analyses) from stored results; linked by the GUI
# and by `imulab-cli report`, which draws on Qt's offscreen platform.
imulab_module(report KEYWORDS ROOT ${PROJECT_SOURCE_DIR}/ui DEPENDS core
              LIBS Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
