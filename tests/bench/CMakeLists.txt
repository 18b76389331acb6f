# Benchmarks: built with the project, run on demand (`cmake --build build --target bench`), never by CTest.
qt_add_executable(bench_simulator bench_simulator.cpp)
target_link_libraries(bench_simulator PRIVATE imulab_core)
# The lab store: writer append rate and CPU share at 2 kHz; 12-hour read and overview times; bytes per hour.
qt_add_executable(bench_store_append bench_store_append.cpp)
target_link_libraries(bench_store_append PRIVATE imulab_core)
qt_add_executable(bench_store_read bench_store_read.cpp)
target_link_libraries(bench_store_read PRIVATE imulab_core)

qt_add_executable(bench_allan bench_allan.cpp)
target_link_libraries(bench_allan PRIVATE imulab_core)
target_compile_definitions(bench_allan PRIVATE IMULAB_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

qt_add_executable(bench_liveview bench_liveview.cpp)
target_link_libraries(bench_liveview PRIVATE imulab_ui imulab_core)

# The six-position wizard's live readout: refresh rate and the longest pause between refreshes.
qt_add_executable(bench_readout bench_readout.cpp)
target_link_libraries(bench_readout PRIVATE imulab_ui imulab_core)

qt_add_executable(bench_review bench_review.cpp)
target_link_libraries(bench_review PRIVATE imulab_ui imulab_core Qt6::Test)

qt_add_executable(bench_decoders bench_decoders.cpp)
target_link_libraries(bench_decoders PRIVATE imulab_core)

qt_add_executable(bench_acquisition bench_acquisition.cpp)
target_link_libraries(bench_acquisition PRIVATE imulab_core)
# The same 2 kHz acquisition recorded into the store (pty + decoder + durable writer), as `record` does.
qt_add_executable(bench_record bench_record.cpp)
target_link_libraries(bench_record PRIVATE imulab_core)

add_custom_target(bench
  COMMAND bench_simulator
  COMMAND bench_allan
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:bench_liveview>
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:bench_readout>
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:bench_review>
  COMMAND bench_store_append
  COMMAND bench_store_read
  COMMAND bench_stored_allan
  COMMAND bench_decoders
  COMMAND bench_acquisition
  COMMAND bench_record
  COMMAND bench_sinefit
  COMMAND bench_report quick
  DEPENDS bench_simulator bench_allan bench_liveview bench_readout bench_review bench_store_append bench_store_read bench_stored_allan bench_decoders bench_acquisition bench_record bench_sinefit bench_report
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  COMMENT "Running imulab benchmarks (bench_allan --scale runs the 24 h x 1 kHz case separately)"
  USES_TERMINAL)
# The noise fit's reported 1σ against the truth over many random records (coverage), by hand.
qt_add_executable(bench_noisefit_coverage bench_noisefit_coverage.cpp)
target_link_libraries(bench_noisefit_coverage PRIVATE imulab_core)
# The Allan deviation of a stored 12 h recording: CLI and GUI end to end against the statistics alone and numpy.
qt_add_executable(bench_stored_allan bench_stored_allan.cpp)
target_link_libraries(bench_stored_allan PRIVATE imulab_ui imulab_core)
target_compile_definitions(bench_stored_allan PRIVATE IMULAB_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                                      IMULAB_CLI_PATH="$<TARGET_FILE:imulab-cli>")
add_dependencies(bench_stored_allan imulab-cli)
# The signal tests' sine fits: a 30 s, 100 Hz run with windows and THD; a 1 h, 1 kHz record.
qt_add_executable(bench_sinefit bench_sinefit.cpp)
target_link_libraries(bench_sinefit PRIVATE imulab_core)
# The campaign report: `imulab-cli report` of a virtual campaign (the paper's by default), and its two halves.
qt_add_executable(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE imulab_report imulab_core)
target_compile_definitions(bench_report PRIVATE IMULAB_CLI_PATH="$<TARGET_FILE:imulab-cli>")
add_dependencies(bench_report imulab-cli)
