// Checkpoint and restart (issue 7): a restarted run continues bit-identically; an interrupted
// run leaves a checkpoint to continue from; a damaged checkpoint is refused and the one before
// it is used; the state does not depend on the thread count beyond round-off.
#include <omp.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/files.h"
#include "run/driver.h"
#include "io/json_reader.h"
#include "run_support.h"

using namespace csph;
namespace fs = std::filesystem;

namespace {

// The paper's ball-plate scene made small: every module a checkpoint must carry runs in it
// (CSPH contact, plasticity, fracture, the clamped rim, the energy tallies).
SceneDesc small_ball_plate(long max_steps, long checkpoint_every, int threads) {
  return load_scene(test::config("ball_plate.json"),
                    {"resolution.h=8e-4", "bodies.1.shape.radius=1.2e-2",
                     "bodies.0.shape.center=[0, 5.4e-3]", "time.dt_s=null", "time.cfl=0.5",
                     "time.max_steps=" + std::to_string(max_steps),
                     "output.checkpoint_every_steps=" + std::to_string(checkpoint_every),
                     "output.history_interval_s=5e-8", "output.frame_interval_s=1e-6",
                     "output.render.enabled=false", "threads=" + std::to_string(threads)});
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `sc` into a fresh `dir` (or continues it from `restart`); returns the final state.
CheckpointData run_into(const SceneDesc& sc, const std::string& dir, const CheckpointData* restart = nullptr,
                        std::function<void(const SharedSnapshot&, long)> on_frame = {}) {
  Simulation sim(sc);
  if (!restart) {
    fs::remove_all(dir);
    prepare_output_dir(dir, false);
  }
  RunOptions opt;
  opt.out_dir = dir;
  opt.quiet = true;
  opt.restart = restart;
  opt.on_frame = std::move(on_frame);
  const RunResult r = run_scene(sim, opt);
  INFO(r.message);
  REQUIRE((r.status == "completed" || r.status == "interrupted"));
  CheckpointData state;
  sim.save_state(state);
  return state;
}

// Every particle array and scalar of two states, byte for byte.
void require_bit_identical(const CheckpointData& a, const CheckpointData& b) {
  REQUIRE(a.records().size() == b.records().size());
  for (const auto& [name, bytes] : a.records()) {
    INFO("record " << name);
    REQUIRE(b.has(name));
    CHECK(bytes == b.get(name));
  }
}

CheckpointData restart_from(const std::string& dir, std::string* log = nullptr) {
  std::string file, msg;
  CheckpointData ck = find_restart_checkpoint(dir, file, msg);
  if (log) *log = msg + "used " + file;
  return ck;
}

}  // namespace

TEST_CASE("a restarted run is bit-identical to an uninterrupted one", "[case][restart]") {
  const std::string base = std::string(CSPH_BINARY_DIR) + "/restart";
  // Uninterrupted: 120 steps. Interrupted: stopped at 80 (checkpoints at 40 and 80), restarted.
  const CheckpointData whole = run_into(small_ball_plate(120, 40, 2), base + "/whole");
  run_into(small_ball_plate(80, 40, 2), base + "/split");
  const CheckpointData ck = restart_from(base + "/split");
  CHECK(ck.get_value<std::int64_t>("sim.step") == 80);
  const SceneDesc sc = checkpoint_scene(ck, "ck", {"time.max_steps=120"});
  const CheckpointData resumed = run_into(sc, base + "/split", &ck);
  require_bit_identical(whole, resumed);
  // The history of the restarted run is the uninterrupted one's, row for row.
  CHECK(read_all(base + "/split/history.csv") == read_all(base + "/whole/history.csv"));
  CHECK(read_all(base + "/split/frames.pvd") == read_all(base + "/whole/frames.pvd"));
  // Only the two newest checkpoints are kept.
  int files = 0;
  for (const auto& e : fs::directory_iterator(base + "/split/checkpoint")) files += e.path().extension() == ".ckpt";
  CHECK(files == 2);
}

TEST_CASE("an interrupted run writes a checkpoint it can be continued from", "[case][restart]") {
  const std::string base = std::string(CSPH_BINARY_DIR) + "/restart_signal";
  const CheckpointData whole = run_into(small_ball_plate(90, 0, 2), base + "/whole");
  // SIGINT arrives while frame 1 is written (step ~25): the step in flight finishes, a
  // checkpoint of that step is written, and the run stops with status "interrupted".
  install_interrupt_handlers();
  auto interrupt = [](const SharedSnapshot&, long index) {
    if (index == 1) std::raise(SIGINT);
  };
  run_into(small_ball_plate(90, 0, 2), base + "/cut", nullptr, interrupt);
  const nlohmann::json summary = nlohmann::json::parse(read_all(base + "/cut/summary.json"));
  CHECK(summary["status"] == "interrupted");
  std::signal(SIGINT, SIG_DFL);
  const CheckpointData ck = restart_from(base + "/cut");
  CHECK(ck.get_value<std::int64_t>("sim.step") < 90);
  const CheckpointData resumed = run_into(checkpoint_scene(ck, "ck", {}), base + "/cut", &ck);
  require_bit_identical(whole, resumed);
  CHECK(read_all(base + "/cut/history.csv") == read_all(base + "/whole/history.csv"));
}

TEST_CASE("a truncated or corrupted checkpoint is refused and the previous one used", "[case][restart]") {
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/restart_damaged";
  run_into(small_ball_plate(60, 20, 2), dir);
  std::vector<fs::path> cks;
  for (const auto& e : fs::directory_iterator(dir + "/checkpoint")) cks.push_back(e.path());
  std::sort(cks.begin(), cks.end());
  REQUIRE(cks.size() == 2);  // steps 40 and 60
  SECTION("one flipped byte") {
    std::string bytes = read_all(cks[1].string());
    bytes[bytes.size() / 2] ^= 0x5a;
    std::ofstream(cks[1], std::ios::binary) << bytes;
    std::string log;
    const CheckpointData ck = restart_from(dir, &log);
    INFO(log);
    CHECK(log.find("checksum") != std::string::npos);
    CHECK(ck.get_value<std::int64_t>("sim.step") == 40);
  }
  SECTION("cut short") {
    fs::resize_file(cks[1], fs::file_size(cks[1]) / 3);
    std::string log;
    const CheckpointData ck = restart_from(dir, &log);
    INFO(log);
    CHECK(log.find("truncated") != std::string::npos);
    CHECK(ck.get_value<std::int64_t>("sim.step") == 40);
  }
  SECTION("none intact") {
    for (const auto& p : cks) fs::resize_file(p, 100);
    std::string file, log;
    // bad input (exit 2), naming each file refused and why
    CHECK_THROWS_WITH(find_restart_checkpoint(dir, file, log),
                      Catch::Contains("no intact checkpoint") && Catch::Contains("truncated"));
  }
}

TEST_CASE("a checkpoint refuses a scene it does not fit and changes it only where allowed", "[case][restart]") {
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/restart_mismatch";
  run_into(small_ball_plate(20, 20, 2), dir);
  const CheckpointData ck = restart_from(dir);
  CHECK_THROWS_AS(checkpoint_scene(ck, "ck", {"resolution.h=4e-4"}), SceneError);
  Simulation other(load_scene(test::config("ball_plate.json"), {"resolution.h=1e-3", "bodies.1.shape.radius=1.2e-2"}));
  CHECK_THROWS_AS(other.restore_state(ck), CheckpointError);
}

TEST_CASE("the state does not depend on the thread count beyond round-off, the history not at all",
          "[case][restart]") {
  // Every pair sum is gathered per particle in a fixed neighbour order and the time step is
  // chosen serially, so one and two threads should agree to the last bit; the issue allows
  // 1e-12 relative.
  const std::string base = std::string(CSPH_BINARY_DIR) + "/restart_threads";
  const CheckpointData one = run_into(small_ball_plate(60, 0, 1), base + "/one");
  const CheckpointData two = run_into(small_ball_plate(60, 0, 2), base + "/two");
  omp_set_num_threads(2);
  std::vector<double> a, b;
  for (const char* name : {"particles.x", "particles.v", "particles.rho", "particles.e", "particles.S"}) {
    const std::size_t n = one.get(name).size() / sizeof(double);
    one.get_array(name, a, n);
    two.get_array(name, b, n);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, std::abs(a[i]));
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / scale);
    INFO(name << ": largest difference " << worst << " of the largest magnitude");
    CHECK(worst <= 1e-12);
  }
  // And what the runs wrote, to the last digit: the tallies (energies, plastic, contact and wall
  // work) are summed in a fixed order (core/ordered_sum.h), not by OpenMP reductions whose
  // round-off follows the team. The driver shrinks the team while the renderer draws, so a
  // history that followed the team would differ from run to run.
  CHECK(read_all(base + "/one/history.csv") == read_all(base + "/two/history.csv"));
}
