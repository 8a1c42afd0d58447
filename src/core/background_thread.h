// Priorities of the threads that write and draw a run's frames, beside a solver whose OpenMP
// threads keep every core busy and wait for each other at every barrier of a step.
//
// run_in_background(): the renderer. On Linux SCHED_IDLE: it runs mostly on a core that no
//   other thread wants. While it has work the solver runs one OpenMP thread fewer (RunOptions::
//   consumer_busy) and so leaves it a core; at normal priority it would instead take turns on a
//   core with a solver thread, which every barrier of the step then waits for. SCHED_IDLE is not
//   absolute: woken onto a busy core it still took that core from the solver's thread that woke
//   it, for 1-3 ms (perf sched, Linux 6.18), so the driver gives up the core before it wakes
//   the renderer (run/driver.cpp, write_frame).
// run_at_low_priority(): the .vtp writer, whose work is short (about 2 ms a frame, most of it a
//   wait on the disk) and does not make the solver yield a thread (that cost the run more than
//   it saved). Nice 19: it takes its turns on a busy core, and less often preempts the solver's
//   thread that wakes it (at normal priority it did, for its whole write: a hand-over of
//   0.02 ms of work took 0.8 ms).
//
// Best effort: where a call is refused or unknown the thread runs as it was.
#pragma once

#ifdef __linux__
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace csph {

inline void run_in_background() {
#ifdef __linux__
  sched_param p{};
  sched_setscheduler(0, SCHED_IDLE, &p);  // 0: the calling thread
#endif
}

inline void run_at_low_priority() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);  // a thread id: this thread only
#endif
}

}  // namespace csph
