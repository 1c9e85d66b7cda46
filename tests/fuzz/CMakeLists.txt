# libFuzzer harnesses, one per reader (docs/fuzzing.md). Configured only with -DMMGKIT_FUZZ=ON,
# which also instruments the libraries they link.
set(MMGKIT_FUZZERS)
function(mmgkit_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} mmgkit_warnings)
  target_compile_definitions(${name} PRIVATE MMGKIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(MMGKIT_FUZZERS ${MMGKIT_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

# The apps' report layer (JSON, text, SVG) is the downstream of the ship and log readers.
mmgkit_add_fuzzer(fuzz_ship_file mmgkit_app mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_particulars_file mmgkit_app mmgkit::estimators mmgkit::database
  mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_marin_log mmgkit_app mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_csv_log mmgkit_app mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_nmea_log mmgkit_app mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_frt_log mmgkit_app mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_scenario_file mmgkit::estimators mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_captive_csv mmgkit::identify mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_simman_captive mmgkit::identify mmgkit::database mmgkit::simulate)
mmgkit_add_fuzzer(fuzz_study_file mmgkit_cli mmgkit::database)

# `cmake --build build-fuzz --target fuzzers` builds the harnesses and only what they need.
add_custom_target(fuzzers DEPENDS ${MMGKIT_FUZZERS})
