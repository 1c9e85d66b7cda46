#include "serve_command.h"

#include <csignal>
#include <iostream>

#include "cli.h"
#include "serve_server.h"

namespace mmgkit::app::cli {

int ServeCommand(const std::vector<std::string>& args) {
  const std::optional<ServeConfig> config = ParseServeArgs(args);
  if (!config) return 0;
  // SIGINT and SIGTERM are taken by sigwait below, not by a handler: blocked here before any
  // thread starts, they stay blocked in the server's threads (which inherit the mask), so the
  // server is stopped from this thread, outside a signal handler.
  // A page closed while a reply is being sent must not end the server: the httplib build sends
  // without MSG_NOSIGNAL (CPPHTTPLIB_SEND_FLAGS 0), so the broken pipe would raise SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  sigset_t signals, previous;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, &previous);
  int signal = 0;
  try {
    SimulatorServer server(*config);
    const int port = server.Start();
    std::cout << "mmgkit serve: http://" << config->host << ":" << port << "/" << std::endl;
    sigwait(&signals, &signal);
    server.Stop();
  } catch (...) {
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    throw;
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  std::cout << "mmgkit serve: stopped (" << (signal == SIGINT ? "SIGINT" : "SIGTERM") << ")"
            << std::endl;
  return 0;
}

}  // namespace mmgkit::app::cli
