// The field registry: every per-particle output field, registered by the module that owns it.
// The .vtp writer and the renderer iterate this list, so a new field needs no writer change.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace csph {

class Simulation;

struct FieldSpec {
  std::string name, unit;
  int components = 1;
  std::vector<std::string> component_names;
  std::function<void(const Simulation&, std::vector<double>&)> fill;  // size n × components
};

// Fields the simulation's modules provide (core fields first, then each module's).
std::vector<FieldSpec> registered_fields(const Simulation& sim);

// A self-contained copy of the state; `wanted` empty = every registered field.
Snapshot make_snapshot(const Simulation& sim, const std::vector<FieldSpec>& specs,
                       const std::vector<std::string>& wanted);
// The same into `s`, reusing its arrays' memory.
void make_snapshot_into(const Simulation& sim, const std::vector<FieldSpec>& specs,
                        const std::vector<std::string>& wanted, Snapshot& s);

// Snapshots for a run's frames, recycled: one handed out returns here, its arrays kept, when its
// last consumer (the .vtp writer, the renderer) lets go of it, so that a frame's snapshot is made
// in memory already in use instead of fresh pages (a page fault each 4 kB: 1.6 ms of the
// solver's thread for 2,640 particles, against 0.1 ms recycled). The snapshots handed out may
// outlive the pool.
class SnapshotPool {
 public:
  // Snapshots kept for reuse: as many as are usually in flight. Two of any size (one shared by
  // the writer and the renderer, a second while the renderer is a frame behind); four while a
  // snapshot is at most kSmallBytes, for a writer that runs behind: at nice 19 beside a solver
  // that keeps both cores busy it took a frame interval a frame (77 ms for 1.2 ms of work, the
  // rod at 2,640 particles), and each snapshot made afresh then cost the solver's thread 2 ms of
  // page faults, two steps. More are made when more are needed, and freed when let go; the pool
  // holds at most 4 × 16 MB, or two snapshots' memory (what the writer's and the renderer's
  // copies took for a while before).
  static constexpr int kKeptSmall = 4, kKeptLarge = 2;
  static constexpr std::size_t kSmallBytes = std::size_t(16) << 20;
  static int kept_for(std::size_t snapshot_bytes) {
    return snapshot_bytes <= kSmallBytes ? kKeptSmall : kKeptLarge;
  }

  SharedSnapshot make(const Simulation& sim, const std::vector<FieldSpec>& specs,
                      const std::vector<std::string>& wanted);
  // Makes as many snapshots as are kept for their size and keeps them: at the run's set-up, so
  // that the first frames too are made in memory already faulted in. Returns how many.
  int warm(const Simulation& sim, const std::vector<FieldSpec>& specs, const std::vector<std::string>& wanted);

 private:
  struct Free {
    std::mutex mutex;
    std::vector<std::unique_ptr<Snapshot>> snapshots;
    int kept = 0;  // how many to keep; set from the size of the first snapshot made
  };
  std::shared_ptr<Free> free_ = std::make_shared<Free>();
};

}  // namespace csph
