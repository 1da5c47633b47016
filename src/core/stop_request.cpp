#include "core/stop_request.hpp"

#include <csignal>

namespace salto {

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void remember_stop(int signal) {
  g_stop_signal = signal;
}
} // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = remember_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stop_signal_here() {
  return static_cast<int>(g_stop_signal);
}

int stop_signal(const Comm& comm) {
  return static_cast<int>(comm.max(static_cast<double>(stop_signal_here())));
}

int stopped_exit_code(int signal) {
  return 128 + signal;
}

const char* signal_name(int signal) {
  return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

} // namespace salto
