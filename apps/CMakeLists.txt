# The report library (mmgkit::app, headers mmgkit/app/): the standard set, JSON, text, SVG
# figures, the HTML report and the all-or-nothing outputs, installed for programs of their own.
mmgkit_add_library(app output.cc report.cc manoeuvre_report.cc svg_plot.cc validation.cc)
# The version in every JSON output and report.
target_compile_definitions(mmgkit_app PUBLIC MMGKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(mmgkit_app PUBLIC mmgkit::simulate mmgkit::estimators mmgkit::database
  nlohmann_json::nlohmann_json)

add_executable(mmgkit main.cc cli.cc manoeuvre_commands.cc scenario_command.cc
  check_helm_command.cc compare_command.cc)
target_compile_definitions(mmgkit PRIVATE
  MMGKIT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  MMGKIT_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/mmgkit")
target_link_libraries(mmgkit PRIVATE mmgkit_app mmgkit::identify mmgkit::estimators mmgkit::database mmgkit::simulate
  Boost::program_options mmgkit_warnings)
install(TARGETS mmgkit RUNTIME DESTINATION bin)
