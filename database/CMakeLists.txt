mmgkit_add_library(database
  src/input_error.cc
  src/units.cc
  src/ship_file.cc
  src/trial_log.cc
  src/particulars_file.cc
  src/ship_file_writer.cc
  src/captive_data.cc
  src/nmea_log.cc
  src/frt_log.cc
  src/scenario_file.cc
  src/study_file.cc)
target_link_libraries(mmgkit_database PUBLIC mmgkit::simulate PRIVATE yaml-cpp)
