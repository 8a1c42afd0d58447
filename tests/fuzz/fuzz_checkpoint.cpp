// libFuzzer target for checkpoints (`csph run --restart`): the container, then what a restart
// does with it — the scene record parsed as a scene, a simulation built from it, the particle
// state restored and checked, the driver record parsed. The input is tried as it is (the
// checksum then refuses nearly every mutation) and with its checksum recomputed, so that
// mutations reach the records. Every step either succeeds or throws the error meant for the
// user (CheckpointError, SceneError, RunFileError); never a crash, a hang or a leak.
#include <cstdint>
#include <cstring>

#include "fuzz_support.h"
#include "io/checkpoint.h"
#include "io/run_files.h"
#include "run/driver.h"
#include "scene/build.h"
#include "io/json_reader.h"
#include "sim/simulation.h"

namespace {

// The steps of a restart after the file is read (main.cpp and run_scene in that order).
void restart_from(const std::string& bytes) {
  const csph::CheckpointData ck = csph::decode_checkpoint(bytes);
  const csph::SceneDesc scene = csph::checkpoint_scene(ck, "fuzz.ckpt", {});
  // A mutated resolution can ask for millions of particles: legal, but too slow to fuzz.
  if (csph::estimate_particle_count(scene) > 4000) return;
  csph::Simulation sim(scene);
  sim.restore_state(ck);
  const csph::DriverState d = csph::DriverState::parse(ck.get("driver"));
  if (csph::DriverState::parse(d.to_json().dump()).frames.size() != d.frames.size())
    csph::fuzz::fail("the driver record reads back as written");
}

void try_restart(const std::string& bytes) {
  try {
    restart_from(bytes);
  } catch (const csph::CheckpointError&) {
  } catch (const csph::SceneError&) {
  } catch (const csph::RunFileError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes = csph::fuzz::text_of(data, size);
  try_restart(bytes);
  // The same bytes with a valid checksum and end mark.
  if (bytes.size() >= 36) {
    const std::size_t body = bytes.size() - 16;
    const std::uint64_t h = csph::fnv1a64(bytes.data(), body);
    std::memcpy(bytes.data() + body, &h, 8);
    std::memcpy(bytes.data() + body + 8, "CKPT_END", 8);
    try_restart(bytes);
  }
  return 0;
}
