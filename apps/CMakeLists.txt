# The report library (mmgkit::app, headers mmgkit/app/): the standard set, JSON, text, SVG
# figures, the HTML report and the all-or-nothing outputs, installed for programs of their own.
mmgkit_add_library(app output.cc report.cc manoeuvre_report.cc svg_plot.cc validation.cc)
# The version in every JSON output and report.
target_compile_definitions(mmgkit_app PUBLIC MMGKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(mmgkit_app PUBLIC mmgkit::simulate mmgkit::estimators mmgkit::database
  nlohmann_json::nlohmann_json)

find_package(Threads REQUIRED)
# The commands (not installed): the mmgkit executable is main.cc over them; batch runs them in
# process, and the Python package links them for its scenario and batch functions.
add_library(mmgkit_cli STATIC commands.cc cli.cc manoeuvre_commands.cc scenario_command.cc
  check_helm_command.cc compare_command.cc batch.cc batch_summary.cc batch_command.cc
  poster.cc poster_command.cc serve_command.cc serve_server.cc ${CMAKE_CURRENT_BINARY_DIR}/serve_assets.cc)
target_include_directories(mmgkit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mmgkit_cli PRIVATE
  MMGKIT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  MMGKIT_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/mmgkit")
# Cairo draws the poster once for both its PDF and SVG surfaces; cpp-httplib serves the
# interactive simulator's page and its orders (README: why each dependency).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(mmgkit_cli PUBLIC mmgkit_app mmgkit::identify mmgkit::estimators
  mmgkit::database mmgkit::simulate Boost::program_options Threads::Threads
  PRIVATE mmgkit_warnings PkgConfig::CAIRO)
# mmgkit serve: the page's files (apps/serve/) embedded in the binary, regenerated when they
# change (CONFIGURE_DEPENDS: a file added there re-runs the glob); yaml-cpp locates the scenario
# file's top-level keys for the order log.
file(GLOB MMGKIT_SERVE_ASSETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.html
  ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.js ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.css)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/serve_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/serve_assets.cc
    "-DASSETS=${MMGKIT_SERVE_ASSETS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/serve_assets.cmake
  DEPENDS ${MMGKIT_SERVE_ASSETS} ${CMAKE_CURRENT_SOURCE_DIR}/serve_assets.cmake
  COMMENT "Embedding the mmgkit serve page" VERBATIM)
target_link_libraries(mmgkit_cli PRIVATE yaml-cpp)
# Public: a program using httplib beside it (the tests' httplib::Client) must be compiled with
# the same CPPHTTPLIB_* definitions as the library Debian built.
target_link_libraries(mmgkit_cli PUBLIC PkgConfig::HTTPLIB)
# MPI is optional: without it `mmgkit batch` runs on the threads of one process only.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; not the deprecated C++ bindings (libmpi_cxx)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(mmgkit_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(mmgkit_cli PRIVATE MMGKIT_HAVE_MPI=1)
  message(STATUS "mmgkit batch: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING})")
else()
  message(STATUS "mmgkit batch: MPI not found, threads only (install libopenmpi-dev)")
endif()

add_executable(mmgkit main.cc)
target_link_libraries(mmgkit PRIVATE mmgkit_cli mmgkit_warnings)
install(TARGETS mmgkit RUNTIME DESTINATION bin)
