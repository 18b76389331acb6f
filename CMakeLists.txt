cmake_minimum_required(VERSION 3.22)
project(ImuLab VERSION 0.1.0 DESCRIPTION "IMU Reliability Lab" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Network SerialPort Sql PrintSupport Test LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto) # SHA-256 at SHA-NI speed: every chunk read is verified
find_package(SQLite3 REQUIRED) # the chunk scan reads the pages Qt SQL's own SQLite holds, without copies
qt_standard_project_setup()

# The version, from one place: the project's, with the commit when built from a git clone
# ("0.1.0+git.1a2b3c4d5e"). imulab --version, imulab-cli --version, the About box, the package, the
# reports and every stored result show this string. A new commit re-runs the configuration.
set(IMULAB_VERSION ${PROJECT_VERSION})
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=10 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE imulab_commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE imulab_git_status ERROR_QUIET)
  if(imulab_git_status EQUAL 0 AND imulab_commit)
    set(IMULAB_VERSION "${PROJECT_VERSION}+git.${imulab_commit}")
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE imulab_git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE imulab_git_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  foreach(f HEAD ${imulab_git_ref} packed-refs)
    if(imulab_git_dir AND EXISTS ${imulab_git_dir}/${f})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${imulab_git_dir}/${f})
    endif()
  endforeach()
endif()
set(IMULAB_MAINTAINER "IMU Reliability Lab developers <dev@imulab.org>")
string(TIMESTAMP IMULAB_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
message(STATUS "imulab ${IMULAB_VERSION}")

add_compile_options(-Wall -Wextra -Wpedantic)
# Qt deprecation macros: a call to an API that Qt deprecated in 6.4 or earlier is a compile error.
add_compile_definitions(QT_DISABLE_DEPRECATED_UP_TO=0x060400)

# imulab_module(NAME [RECURSE] [KEYWORDS] [ROOT DIR] [EXCLUDE subfolder...] [DEPENDS module...] [LIBS target...])
# One static library, imulab_NAME, of the .h/.cpp files of the calling folder (and its subfolders with
# RECURSE, except the EXCLUDEd ones: a module of their own). DEPENDS names the modules it may include and links (`core`: all of core/);
# tests/layers/check_layers.py reads these declarations and fails on any include outside them.
# Our code uses Q_SIGNALS/Q_EMIT (QT_NO_KEYWORDS); KEYWORDS is for code that includes QCustomPlot.
function(imulab_module name)
  cmake_parse_arguments(M "RECURSE;KEYWORDS" "ROOT" "EXCLUDE;DEPENDS;LIBS" ${ARGN})
  if(M_RECURSE)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS *.h *.cpp)
    foreach(sub ${M_EXCLUDE})
      list(FILTER sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${sub}/")
    endforeach()
  else()
    file(GLOB sources CONFIGURE_DEPENDS *.h *.cpp)
  endif()
  qt_add_library(imulab_${name} STATIC ${sources})
  if(NOT M_ROOT)
    set(M_ROOT ${IMULAB_CORE_INCLUDES})
  endif()
  target_include_directories(imulab_${name} PUBLIC ${M_ROOT})
  list(TRANSFORM M_DEPENDS PREPEND imulab_)
  target_link_libraries(imulab_${name} PUBLIC Qt6::Core ${M_DEPENDS} ${M_LIBS})
  if(NOT M_KEYWORDS)
    target_compile_definitions(imulab_${name} PRIVATE QT_NO_KEYWORDS)
  endif()
  # `#pragma omp simd` on the analysis kernels: vectorised reductions, no OpenMP runtime.
  target_compile_options(imulab_${name} PRIVATE -fopenmp-simd)
  if(CMAKE_CURRENT_SOURCE_DIR MATCHES "^${PROJECT_SOURCE_DIR}/core/")
    target_link_libraries(imulab_core INTERFACE imulab_${name})
  endif()
endfunction()

# imulab_program(NAME FOLDER DIR [DEPENDS module...] [LIBS target...] [EXCLUDE file...]): an executable
# of DIR's sources, but the EXCLUDEd files.
function(imulab_program name)
  cmake_parse_arguments(M "" "FOLDER" "DEPENDS;LIBS;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${M_FOLDER}/*.h ${M_FOLDER}/*.cpp)
  foreach(f ${M_EXCLUDE}) # files of the folder another program of it builds instead
    list(FILTER sources EXCLUDE REGEX "/${f}$")
  endforeach()
  qt_add_executable(${name} ${sources})
  list(TRANSFORM M_DEPENDS PREPEND imulab_)
  target_link_libraries(${name} PRIVATE ${M_DEPENDS} ${M_LIBS})
endfunction()

enable_testing()
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(packaging)
add_subdirectory(tests)
