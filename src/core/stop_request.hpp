#pragma once
// SIGINT and SIGTERM ask a run to stop: the loop ends at the next step, the
// outputs so far (and the LES checkpoint) are written, and salto exits with
// 128 + the signal number, as shells report a signalled command.
#include "core/mpi_comm.hpp"

namespace salto {

void install_stop_handlers();
// Collective: the signal one rank has seen (0: none). Every rank calls it.
int stop_signal(const Comm& comm);
// The local flag alone, for loops that cannot call collectives.
int stop_signal_here();
// Exit code and message of a run that stopped on a signal.
int stopped_exit_code(int signal);
const char* signal_name(int signal);

} // namespace salto
