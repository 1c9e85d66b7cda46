// The extension module mmgkit._mmgkit: the double-typed library API for the pure-Python layer
// mmgkit/__init__.py (keyword arguments, docstrings, Result objects). One Register function per
// file of this folder; a new group of functions is one more file and one more line here.
#include "common.h"

PYBIND11_MODULE(_mmgkit, m) {
  using namespace mmgkit::python;
  m.doc() = "mmgkit's C++ library (MMG ship manoeuvring); use the package mmgkit, not this module";
  m.attr("__version__") = MMGKIT_VERSION;
  m.attr("SOURCE_DATA_DIR") = MMGKIT_SOURCE_DATA_DIR;
  m.attr("INSTALL_DATA_DIR") = MMGKIT_INSTALL_DATA_DIR;
  RegisterErrors(m);
  RegisterShip(m);
  RegisterManoeuvres(m);
  RegisterBatch(m);
  RegisterLogs(m);
  RegisterIdentify(m);
}
