# One Qt Test executable per class or feature, mirroring the source tree, all registered with CTest.
# Core tests need no display; GUI tests run on the offscreen platform. Settings and data go to a
# per-test scratch home so a run never touches the developer's own configuration.
set(IMULAB_TEST_HOME ${CMAKE_BINARY_DIR}/test-home)
set(IMULAB_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(imulab_add_test name source)
  cmake_parse_arguments(T "GUI;REFDATA" "" "LIBS;LABELS" ${ARGN})
  qt_add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE imulab_core Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${IMULAB_TESTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}) # TestSupport.h; the folder's own
  target_compile_definitions(${name} PRIVATE IMULAB_CLI_PATH="$<TARGET_FILE:imulab-cli>"
                                             IMULAB_GUI_PATH="$<TARGET_FILE:imulab>"
                                             IMULAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_property(GLOBAL APPEND PROPERTY IMULAB_REGISTERED_TESTS ${name})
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

# Each folder registers its own tests (add_subdirectory: a missing folder is an error, not a silent gap).
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(tools)
# The layering: every #include against the modules' declared DEPENDS (tests/layers/check_layers.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME check_layers COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})
# ... and the check itself, on small trees with an upward include, an undeclared neighbour, a cycle.
add_test(NAME check_layers_selftest COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_check_layers.py)
# No Qt SQL, db() handle or SQL text outside core/store (tools/check-no-sql-outside-store; tst_checknosql tests it).
add_test(NAME check_no_sql COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check-no-sql-outside-store ${PROJECT_SOURCE_DIR})

# The Debian package: built from this tree by CPack, unpacked, run, validated (tests/packaging/tst_package.sh).
add_test(NAME tst_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/tst_package.sh ${CMAKE_BINARY_DIR} ${IMULAB_VERSION})
set_tests_properties(tst_package PROPERTIES TIMEOUT 600)

# A tst_*.cpp that no folder registers would never run: refuse to configure instead.
file(GLOB_RECURSE _sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS tst_*.cpp)
get_property(_registered GLOBAL PROPERTY IMULAB_REGISTERED_TESTS)
foreach(s IN LISTS _sources)
  get_filename_component(n ${s} NAME_WE)
  if(NOT n IN_LIST _registered)
    message(FATAL_ERROR "tests/${s} is not registered: add imulab_add_test(${n} ...) to its folder's CMakeLists.txt")
  endif()
endforeach()

add_subdirectory(bench)
add_subdirectory(screenshots)

