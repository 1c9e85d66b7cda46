// `mmgkit batch STUDY -o DIR` in process: apps/commands.h Dispatch without a Capture (the batch
// makes its own, one per run on each worker thread; one of this thread's would be overwritten
// by every run done here). Its summary text, printed on standard output by the command, is
// returned instead; the lines it writes on standard error stay there. Without the GIL.
#include <pybind11/stl.h>

#include <csignal>
#include <iostream>
#include <mutex>
#include <sstream>

#include "cli.h"
#include "commands.h"
#include "common.h"

namespace mmgkit::python {
namespace {

// One batch at a time: each uses every core it is given, and the command sets the process's
// SIGINT and SIGTERM handlers and std::cout, which are restored here afterwards.
std::mutex batch_mutex;

// (exit status, what the command printed on standard output).
py::tuple Batch(const std::vector<std::string>& args) {
  if (app::cli::CurrentCapture())  // cannot be (no capture outlives a call), but never nested
    throw std::logic_error("batch inside a capture");
  int status = 0;
  std::ostringstream text;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(batch_mutex);
    // The command's handlers finish the runs in hand on Ctrl-C; Python's are put back after.
    struct sigaction old_int {}, old_term {};
    sigaction(SIGINT, nullptr, &old_int);
    sigaction(SIGTERM, nullptr, &old_term);
    std::streambuf* old_out = std::cout.rdbuf(text.rdbuf());
    try {
      status = app::cli::Dispatch("batch", args);
    } catch (...) {
      std::cout.rdbuf(old_out);
      sigaction(SIGINT, &old_int, nullptr);
      sigaction(SIGTERM, &old_term, nullptr);
      throw;
    }
    std::cout.rdbuf(old_out);
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
  return py::make_tuple(status, text.str());
}

}  // namespace

void RegisterBatch(py::module_& m) {
  m.def("batch", &Batch, py::arg("args"),
        "`mmgkit batch ARGS` in process: (exit status, the summary text it printed).");
}

}  // namespace mmgkit::python
