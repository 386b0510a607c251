#pragma once
// Shutdown signals, taken synchronously: main() blocks them before any thread starts, and the
// command loops wait for them with sigtimedwait() instead of handlers.

#include <chrono>

namespace gpmppi::tools {

/// Blocks SIGINT, SIGTERM, SIGCHLD and SIGUSR1 (a save request) in the calling thread (and the
/// threads it starts later).
void block_shutdown_signals();
/// Unblocks them again (in a forked child before exec).
void unblock_shutdown_signals();
/// Waits until one of them arrives or deadline passes; returns the signal, or 0 on time-out.
int wait_signal(std::chrono::steady_clock::time_point deadline);
/// Waits for up to timeout; true when SIGINT or SIGTERM arrived.
bool shutdown_requested(std::chrono::steady_clock::duration timeout);
/// now + seconds, or time_point::max() for seconds <= 0.
std::chrono::steady_clock::time_point deadline_after(double seconds);

}  // namespace gpmppi::tools
