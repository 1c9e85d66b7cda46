// The commands of the mmgkit command line, by name (apps/ internal).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mmgkit::app::cli {

// A command name Dispatch does not know.
struct UnknownCommand : std::runtime_error {
  explicit UnknownCommand(const std::string& name)
      : std::runtime_error("unknown command '" + name + "'") {}
};

// Runs one command (its name and its arguments after the name) and returns its exit status;
// throws what the command throws (UsageError, InputError, SimulationError, ...).
int Dispatch(const std::string& command, const std::vector<std::string>& args);

// The whole command line: prints errors and returns the exit status (0, 1 error, 2 usage).
int Main(int argc, char** argv);

}  // namespace mmgkit::app::cli
