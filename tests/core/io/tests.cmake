# Live acquisition: protocol decoders, sources, the pty end-to-end tests, the convert/emulate commands.
imulab_add_test(tst_mavlinkdecoder core/io/tst_mavlinkdecoder.cpp REFDATA)
imulab_add_test(tst_vectornavdecoder core/io/tst_vectornavdecoder.cpp REFDATA)
imulab_add_test(tst_xsensdecoder core/io/tst_xsensdecoder.cpp REFDATA)
imulab_add_test(tst_textlinedecoder core/io/tst_textlinedecoder.cpp REFDATA)
imulab_add_test(tst_decoder_fuzz core/io/tst_decoder_fuzz.cpp)
imulab_add_test(tst_decoder_property core/io/tst_decoder_property.cpp)
imulab_add_test(tst_serialsource core/io/tst_serialsource.cpp)
imulab_add_test(tst_recordingsink core/io/tst_recordingsink.cpp)
imulab_add_test(tst_timemapper core/io/tst_timemapper.cpp)
imulab_add_test(tst_deviceresponder core/io/tst_deviceresponder.cpp)
imulab_add_test(tst_simulatedsource core/io/tst_simulatedsource.cpp)
imulab_add_test(tst_cli_io app/tst_cli_io.cpp)
add_dependencies(tst_cli_io imulab-cli)
# imulab-cli record: the virtual IMU and a pty device into the lab database, as the real binary.
imulab_add_test(tst_cli_record app/tst_cli_record.cpp)
add_dependencies(tst_cli_record imulab-cli)

# libFuzzer target for the decoders: only with clang and -DIMULAB_FUZZ=ON (not part of CTest; the
# randomised tst_decoder_fuzz above runs in every build).
option(IMULAB_FUZZ "Build the libFuzzer decoder target fuzz_decoders (needs clang)" OFF)
if(IMULAB_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB imulab_protocol_sources ${PROJECT_SOURCE_DIR}/core/io/protocol/*.cpp)
  add_executable(fuzz_decoders fuzz/fuzz_decoders.cpp ${imulab_protocol_sources})
  target_include_directories(fuzz_decoders PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_compile_options(fuzz_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_decoders PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_decoders PRIVATE Qt6::Core)
endif()
