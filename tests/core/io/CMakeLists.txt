imulab_add_test(tst_csvsamplewriter tst_csvsamplewriter.cpp)
# Live acquisition: protocol decoders, sources, the pty end-to-end tests, the convert/emulate commands.
imulab_add_test(tst_mavlinkdecoder tst_mavlinkdecoder.cpp REFDATA)
imulab_add_test(tst_vectornavdecoder tst_vectornavdecoder.cpp REFDATA)
imulab_add_test(tst_xsensdecoder tst_xsensdecoder.cpp REFDATA)
imulab_add_test(tst_textlinedecoder tst_textlinedecoder.cpp REFDATA)
imulab_add_test(tst_decoder_fuzz tst_decoder_fuzz.cpp)
imulab_add_test(tst_decoder_property tst_decoder_property.cpp)
imulab_add_test(tst_serialsource tst_serialsource.cpp)
imulab_add_test(tst_timemapper tst_timemapper.cpp)
imulab_add_test(tst_deviceresponder tst_deviceresponder.cpp)
imulab_add_test(tst_simulatedsource tst_simulatedsource.cpp)

# libFuzzer target for the decoders: only with clang and -DIMULAB_FUZZ=ON (not part of CTest; the
# randomised tst_decoder_fuzz above runs in every build).
option(IMULAB_FUZZ "Build the libFuzzer decoder target fuzz_decoders (needs clang)" OFF)
if(IMULAB_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB imulab_protocol_sources ${PROJECT_SOURCE_DIR}/core/io/protocol/*.cpp)
  add_executable(fuzz_decoders ${IMULAB_TESTS_DIR}/fuzz/fuzz_decoders.cpp ${imulab_protocol_sources})
  target_include_directories(fuzz_decoders PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_compile_options(fuzz_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_decoders PRIVATE Qt6::Core)
endif()
