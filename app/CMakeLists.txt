# The two composition roots: the bench GUI and the batch command-line tool (one Command class per
# `imulab-cli` command, each in its own pair of files under cli/).
imulab_program(imulab FOLDER imulab DEPENDS ui core)
imulab_program(imulab-cli FOLDER cli DEPENDS core report)
target_include_directories(imulab-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imulab-cli PRIVATE QT_NO_KEYWORDS)
