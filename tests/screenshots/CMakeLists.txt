# The screenshot tour: a tool, not a test (take.sh runs it under Xvfb).
qt_add_executable(screenshot_tour tour.cpp)
target_link_libraries(screenshot_tour PRIVATE imulab_ui imulab_core Qt6::Test)
# The six-position wizard's pages, on the virtual IMU.
qt_add_executable(screenshot_wizard wizard_tour.cpp)
target_link_libraries(screenshot_wizard PRIVATE imulab_ui imulab_core Qt6::Test)
# The Campaign tab: a quick campaign made, its vibration running, run up to the comparison.
qt_add_executable(screenshot_campaign campaign_tour.cpp)
target_link_libraries(screenshot_campaign PRIVATE imulab_ui imulab_core Qt6::Test)
# The vibration profile's ASD plot with a control spectrum.
qt_add_executable(screenshot_asd asd_tour.cpp)
target_link_libraries(screenshot_asd PRIVATE imulab_ui imulab_core Qt6::Test)
# The vibration tracker page, on the virtual shaker.
qt_add_executable(screenshot_tracker tracker_tour.cpp)
target_link_libraries(screenshot_tracker PRIVATE imulab_ui imulab_core Qt6::Test)
