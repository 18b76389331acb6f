# The two composition roots: the bench GUI and the batch command-line tool.
qt_add_executable(imulab imulab/main.cpp)
target_link_libraries(imulab PRIVATE imulab_ui imulab_core)


# One file per `imulab-cli` command under cli/, each declaring its Command (cli/Command.h).
file(GLOB imulab_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
qt_add_executable(imulab-cli ${imulab_cli_sources})
target_include_directories(imulab-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imulab-cli PRIVATE imulab_core)
target_compile_definitions(imulab-cli PRIVATE QT_NO_KEYWORDS)
