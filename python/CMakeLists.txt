# The Python package mmgkit: the extension module mmgkit._mmgkit (pybind11, double-typed API
# only) and the pure-Python layer mmgkit/__init__.py. Built into ${build}/python/mmgkit, so that
# PYTHONPATH=${build}/python imports it from the build tree (docs/python.md).

# An instrumented build's extension could not be loaded by an uninstrumented interpreter.
if(MMGKIT_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "mmgkit Python package: skipped (sanitizer or fuzzing build)")
  return()
endif()

# Debian's interpreter has numpy and pytest; a pyenv `python3` earlier on PATH may not. pybind11
# 2.10 finds Python with its FindPythonLibsNew (PYTHON_EXECUTABLE) unless PYBIND11_FINDPYTHON
# is set (then FindPython: Python_EXECUTABLE), so both are set unless the user gave one.
if(NOT DEFINED PYTHON_EXECUTABLE AND NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()

# Inside find_package(pybind11), 2.10's FindPythonLibsNew is REQUIRED: without python3-dev the
# configure would stop there. So the interpreter and headers are looked for first.
if(DEFINED PYTHON_EXECUTABLE)
  set(Python3_EXECUTABLE ${PYTHON_EXECUTABLE})
elseif(DEFINED Python_EXECUTABLE)
  set(Python3_EXECUTABLE ${Python_EXECUTABLE})
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "mmgkit Python package: skipped (Python 3 development files not found; "
                 "apt-get install python3-dev, or -DMMGKIT_BUILD_PYTHON=OFF)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "mmgkit Python package: skipped (pybind11 not found; apt-get install "
                 "pybind11-dev, or -DMMGKIT_BUILD_PYTHON=OFF)")
  return()
endif()
if(DEFINED PYTHON_EXECUTABLE)
  set(MMGKIT_PYTHON ${PYTHON_EXECUTABLE})
else()
  set(MMGKIT_PYTHON ${Python_EXECUTABLE})
endif()
set(MMGKIT_PYTHON ${MMGKIT_PYTHON} PARENT_SCOPE)  # tests/CMakeLists.txt runs pytest with it
message(STATUS "mmgkit Python package: with ${MMGKIT_PYTHON}")

# One file per group of functions; a new group is one more file here and one Register call in
# module.cc (docs/python.md). NO_EXTRAS: no link-time optimisation (it buys nothing here, and an
# LTO internal compiler error was seen once with concurrent builds) and no stripping.
pybind11_add_module(_mmgkit MODULE NO_EXTRAS
  src/module.cc
  src/common.cc
  src/errors.cc
  src/ship.cc
  src/manoeuvres.cc
  src/batch.cc
  src/logs.cc
  src/identify.cc)
target_compile_definitions(_mmgkit PRIVATE
  MMGKIT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  MMGKIT_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/mmgkit")
# The commands of the command line (apps/commands.h Dispatch, apps/cli.h Capture), which the
# manoeuvres, scenarios and batches run in process.
target_link_libraries(_mmgkit PRIVATE mmgkit_cli mmgkit_app mmgkit::identify mmgkit::estimators
  mmgkit::database mmgkit::simulate mmgkit_warnings)

# The package in the build tree: the module beside a copy of the Python layer.
set(MMGKIT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/mmgkit)
set_target_properties(_mmgkit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MMGKIT_PYTHON_PACKAGE_DIR})
configure_file(mmgkit/__init__.py ${MMGKIT_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)
set(MMGKIT_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

# Relative to the prefix, so that `cmake --install build --prefix P` stays inside P; the default
# lib/python3.X/dist-packages is on Debian's path for the prefix /usr/local.
if(DEFINED PYTHON_VERSION_MAJOR)
  set(_version ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})
else()
  set(_version ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR})
endif()
set(MMGKIT_PYTHON_INSTALL_DIR "lib/python${_version}/dist-packages" CACHE STRING
    "where `cmake --install` puts the Python package mmgkit (relative to the prefix)")
install(TARGETS _mmgkit LIBRARY DESTINATION ${MMGKIT_PYTHON_INSTALL_DIR}/mmgkit)
install(FILES mmgkit/__init__.py DESTINATION ${MMGKIT_PYTHON_INSTALL_DIR}/mmgkit)
