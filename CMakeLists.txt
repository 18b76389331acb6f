cmake_minimum_required(VERSION 3.22)
project(ImuLab VERSION 0.1.0 DESCRIPTION "IMU Reliability Lab" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets SerialPort Sql PrintSupport Test LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto) # SHA-256 at SHA-NI speed: every chunk read is verified
qt_standard_project_setup()

add_compile_options(-Wall -Wextra -Wpedantic)
# Qt deprecation macros: refuse APIs newer than the 6.4 we ship against. Our own code uses
# Q_SIGNALS/Q_EMIT (QT_NO_KEYWORDS on our targets); QCustomPlot's header needs the keywords.
add_compile_definitions(QT_DISABLE_DEPRECATED_UP_TO=0x060400)

enable_testing()
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(tests)
