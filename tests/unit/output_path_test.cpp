// What the frames' path rests on: sums whose result does not depend on the thread count
// (core/ordered_sum.h), snapshots recycled without being shared twice (SnapshotPool,
// sim/fields.h), and files written in pieces that appear whole or not at all (AtomicFile).
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/ordered_sum.h"
#include "io/files.h"
#include "scene/scene.h"
#include "sim/fields.h"
#include "sim/simulation.h"
#include "support.h"

using namespace csph;
namespace fs = std::filesystem;

namespace {

// Terms whose sum is sensitive to the order of addition: magnitudes from 1e-8 to 1e8, both signs.
double term(int i) { return std::sin(0.37 * i) * std::pow(10.0, (i * 7919) % 17 - 8); }

std::string bits(double x) {
  unsigned long long u;
  std::memcpy(&u, &x, sizeof u);
  return std::to_string(u);
}

}  // namespace

TEST_CASE("ordered_sum gives the same bits on any team, the blocks' sum in their order", "[unit][output]") {
  const int n = 100003;  // not a multiple of the block
  // The reference: blocks of 512 summed in index order, the block sums added in block order.
  double ref = 0.0;
  for (int b = 0; b * 512 < n; ++b) {
    double s = 0.0;
    for (int i = b * 512; i < std::min(n, (b + 1) * 512); ++i) s += term(i);
    ref += s;
  }
  const int threads0 = omp_get_max_threads();
  for (int threads : {1, 2, 3, 4}) {
    omp_set_num_threads(threads);
    const auto [s, c] = ordered_sum<2, 512>(n, [](int i, std::array<double, 2>& acc) {
      acc[0] += term(i);
      acc[1] += 1.0;
    });
    const auto d = ordered_sum<1, 512, true>(n, [](int i, std::array<double, 1>& acc) { acc[0] += term(i); });
    INFO(threads << " threads");
    CHECK(bits(s) == bits(ref));
    CHECK(bits(d[0]) == bits(ref));
    CHECK(c == double(n));
  }
  omp_set_num_threads(threads0);
  CHECK(ordered_sum<1, 64>(0, [](int, std::array<double, 1>& acc) { acc[0] += 1.0; })[0] == 0.0);
}

TEST_CASE("SnapshotPool: a snapshot comes back when its last holder lets go, and is reused", "[unit][output]") {
  SceneDesc sc = load_scene(std::string(CSPH_SOURCE_DIR) + "/configs/rod_impact.json", {"resolution.h=8e-4"});
  Simulation sim(sc);
  const auto specs = registered_fields(sim);
  const std::vector<std::string> wanted;  // every field
  SnapshotPool pool;
  const Snapshot fresh = make_snapshot(sim, specs, wanted);
  const Snapshot* first = nullptr;
  {
    SharedSnapshot a = pool.make(sim, specs, wanted);
    first = a.get();
    SharedSnapshot b = pool.make(sim, specs, wanted);
    CHECK(b.get() != a.get());  // a is held: never handed out twice
    SharedSnapshot a2 = a;       // a second holder (the renderer beside the writer)
    a.reset();
    SharedSnapshot c = pool.make(sim, specs, wanted);
    CHECK(c.get() != first);  // still held by a2
  }
  // All let go: the next one is a recycled one, with the same content as a fresh snapshot.
  SharedSnapshot d = pool.make(sim, specs, wanted);
  REQUIRE(d->size() == fresh.size());
  CHECK(d->x == fresh.x);
  CHECK(d->y == fresh.y);
  REQUIRE(d->fields.size() == fresh.fields.size());
  for (std::size_t k = 0; k < fresh.fields.size(); ++k) {
    CHECK(d->fields[k].name == fresh.fields[k].name);
    CHECK(d->fields[k].data == fresh.fields[k].data);
  }
  // A snapshot may outlive its pool.
  SharedSnapshot e;
  {
    SnapshotPool short_lived;
    e = short_lived.make(sim, specs, {"pressure"});
  }
  REQUIRE(e->fields.size() == 1);
  CHECK(e->fields[0].name == "pressure");
  e.reset();  // returned to a pool that is gone: freed, no crash (and no leak under ASan)
}

TEST_CASE("SnapshotPool keeps four small snapshots, two large ones", "[unit][output]") {
  // The policy (fields.h): four while a snapshot is at most 16 MB, two above.
  CHECK(SnapshotPool::kept_for(1 << 20) == 4);
  CHECK(SnapshotPool::kept_for(SnapshotPool::kSmallBytes) == 4);
  CHECK(SnapshotPool::kept_for(SnapshotPool::kSmallBytes + 1) == 2);
  SceneDesc sc = load_scene(std::string(CSPH_SOURCE_DIR) + "/configs/rod_impact.json", {"resolution.h=8e-4"});
  Simulation sim(sc);
  const auto specs = registered_fields(sim);
  const std::vector<std::string> wanted;
  SnapshotPool pool;
  REQUIRE(pool.warm(sim, specs, wanted) == 4);  // the rod at h = 0.8 mm: a few kB a snapshot
  // Four in flight at once (a writer three frames behind) all come from the warmed pool, and
  // all four go back: the next four are the same snapshots again.
  std::set<const Snapshot*> first, second;
  {
    std::vector<SharedSnapshot> held;
    for (int k = 0; k < 4; ++k) held.push_back(pool.make(sim, specs, wanted));
    for (const auto& h : held) first.insert(h.get());
  }
  {
    std::vector<SharedSnapshot> held;
    for (int k = 0; k < 5; ++k) held.push_back(pool.make(sim, specs, wanted));
    for (int k = 0; k < 4; ++k) second.insert(held[k].get());
  }
  CHECK(first.size() == 4);
  CHECK(second == first);
}

TEST_CASE("AtomicFile: the file appears whole on commit, and not at all without it", "[unit][output]") {
  const fs::path dir = test::scratch_dir("csph_output_path_test", "atomic");
  const fs::path path = dir / "doc.txt";
  {
    AtomicFile f(path.string());
    f.write("abc", 3);
    f.write("", 0);
    f.write("def", 3);
    CHECK_FALSE(fs::exists(path));  // not before the commit
    f.commit();
    CHECK_THROWS_AS(f.write("x", 1), IoError);
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == "abcdef");
  {
    AtomicFile g(path.string());
    g.write("partial", 7);
  }  // destroyed uncommitted: the old file stays, no temporary is left
  std::ifstream again(path, std::ios::binary);
  std::stringstream ss2;
  ss2 << again.rdbuf();
  CHECK(ss2.str() == "abcdef");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  CHECK(files == 1);
  CHECK_THROWS_AS(AtomicFile((dir / "no_such_dir" / "x").string()), IoError);
}
