// The readers of a run directory (src/io/run_files.h) and the one-writer lock (src/io/dir_lock.h):
// names that leave the directory, files of the wrong kind, .vtp headers past the memory guard or
// the file's size, CSV tables, and a second lock on a locked directory.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "support.h"
#include "io/dir_lock.h"
#include "io/run_files.h"

using namespace csph;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return test::scratch_dir("csph_run_files_test", name); }

std::string refusal_of_name(const std::string& dir, const std::string& name) {
  try {
    path_in_run_dir(dir, name, "frames.pvd");
  } catch (const RunFileError& e) {
    return e.what();
  }
  return "";
}

std::string vtp_refusal(const std::string& head, std::uint64_t size) {
  try {
    check_vtp_header(head, size, "f.vtp");
  } catch (const RunFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("run files: names inside the directory only", "[unit][run_files]") {
  const fs::path d = scratch("names");
  CHECK(refusal_of_name(d, "vtp/frame_00000.vtp").empty());
  CHECK_THAT(refusal_of_name(d, "../../etc/passwd"), Catch::Contains("'..'"));
  CHECK_THAT(refusal_of_name(d, "vtp/../../x.vtp"), Catch::Contains("'..'"));
  CHECK_THAT(refusal_of_name(d, "/etc/passwd"), Catch::Contains("absolute path"));
  CHECK_THAT(refusal_of_name(d, ""), Catch::Contains("empty"));
  CHECK_THAT(refusal_of_name(d, std::string("a\0b", 3)), Catch::Contains("control characters"));
  fs::create_directory_symlink("/etc", d / "vtp" / "out");
  CHECK_THAT(refusal_of_name(d, "vtp/out/passwd"), Catch::Contains("outside the run directory"));
}

TEST_CASE("run files: only regular files of a bounded size are read", "[unit][run_files]") {
  const fs::path d = scratch("kinds");
  CHECK_THROWS_WITH(read_regular_file((d / "vtp").string(), 100, "history"), Catch::Contains("found a directory"));
  REQUIRE(mkfifo((d / "fifo").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(read_regular_file((d / "fifo").string(), 100, "history"), Catch::Contains("found a FIFO"));
  std::ofstream(d / "big") << std::string(101, 'x');
  CHECK_THROWS_WITH(read_regular_file((d / "big").string(), 100, "history"), Catch::Contains("more than the 100"));
  CHECK(read_regular_file((d / "big").string(), 101, "history").size() == 101);
}

TEST_CASE("run files: .vtp headers are checked against the memory guard and the file size", "[unit][run_files]") {
  const auto head = [](const std::string& n, const std::string& extra = "") {
    return "<VTKFile type=\"PolyData\"" + extra + "><PolyData><Piece NumberOfPoints=\"" + n +
           "\" NumberOfVerts=\"" + n + "\"><Points><DataArray NumberOfComponents=\"3\"/></Points></Piece>";
  };
  CHECK(vtp_refusal(head("100"), 10000).empty());
  CHECK_THAT(vtp_refusal(head("1000000000000"), 10000), Catch::Contains("memory guard"));
  CHECK_THAT(vtp_refusal(head("100000"), 10000), Catch::Contains("more than its 10000 bytes can hold"));
  CHECK(vtp_refusal(head("100000", " compressor=\"vtkZLibDataCompressor\""), 10000).empty());
  CHECK_THAT(vtp_refusal(head("-1"), 10000), Catch::Contains("expected a whole number"));
  CHECK_THAT(vtp_refusal("<VTKFile type=\"UnstructuredGrid\">", 10000), Catch::Contains("PolyData"));
  CHECK_THAT(vtp_refusal("<VTKFile type=\"PolyData\"><PolyData></PolyData>", 10000), Catch::Contains("no <Piece>"));
  CHECK_THAT(vtp_refusal(head("10", "") + "<DataArray NumberOfComponents=\"100000\"/>", 10000),
             Catch::Contains("NumberOfComponents"));
}

TEST_CASE("run files: CSV tables", "[unit][run_files]") {
  const CsvTable t = parse_csv_table("a, b\r\n1,2\n\n3 , 4e-3\n", "h.csv");
  REQUIRE(t.columns == std::vector<std::string>{"a", "b"});
  CHECK(*t.column("b") == std::vector<double>{2.0, 4e-3});
  CHECK_THROWS_WITH(parse_csv_table("a,b\n1\n", "h.csv"), Catch::Contains("h.csv:2: 1 values for 2 columns"));
  CHECK_THROWS_WITH(parse_csv_table("a,b\n1,x\n", "h.csv"), Catch::Contains("'x' in column b is not a number"));
  CHECK_THROWS_WITH(parse_csv_table("", "h.csv"), Catch::Contains("is empty"));
  CHECK_THROWS_WITH(parse_csv_table(std::string(5000, ','), "h.csv"), Catch::Contains("more than 4096 columns"));
  CHECK(history_rows_up_to("t,step\n0,0\n1,1\n2,2\n3,", "t,step", 1, "h.csv") == "t,step\n0,0\n1,1\n");
  CHECK_THROWS_WITH(history_rows_up_to("x,y\n", "t,step", 1, "h.csv"), Catch::Contains("not this run's columns"));
}

TEST_CASE("run files: text CSV tables with quoted cells (study.csv)", "[unit][run_files]") {
  // As study.cpp writes a key with a comma, a vector value and a message with a quote and a line end.
  const TextCsv t = parse_text_csv(
      "run,\"a,b\",bodies.0.velocity,status,message\r\n"
      "run_000,1,\"[0,-200]\",completed,\n"
      "\n"
      "run_001, 2 ,\"[0,-300]\",unstable,\"said \"\"no\"\"\nthen\"\n"
      "run_002,3,\"\",error,x",
      "study.csv");
  REQUIRE(t.columns == std::vector<std::string>{"run", "a,b", "bodies.0.velocity", "status", "message"});
  REQUIRE(t.rows.size() == 3);
  CHECK(t.rows[0] == std::vector<std::string>{"run_000", "1", "[0,-200]", "completed", ""});
  CHECK(t.rows[1] == std::vector<std::string>{"run_001", "2", "[0,-300]", "unstable", "said \"no\"\nthen"});
  CHECK(t.rows[2][2] == "");
  CHECK(t.lines == std::vector<std::size_t>{2, 4, 6});
  CHECK(t.column("status") == 3);
  CHECK(t.column("nope") == -1);
  CHECK_THROWS_WITH(parse_text_csv("a,b\n1\n", "s.csv"), Catch::Contains("s.csv:2: 1 cells for 2 columns"));
  CHECK_THROWS_WITH(parse_text_csv("a,b\n1,\"x\n", "s.csv"), Catch::Contains("s.csv:2: a quote is not closed"));
  CHECK_THROWS_WITH(parse_text_csv("a,b\n1,\"x\"y\n", "s.csv"), Catch::Contains("text after a closing quote"));
  CHECK_THROWS_WITH(parse_text_csv(" \n", "s.csv"), Catch::Contains("is empty"));
  CHECK_THROWS_WITH(parse_text_csv(std::string(5000, ','), "s.csv"), Catch::Contains("more than 4096 columns"));
}

TEST_CASE("dir lock: one writer, released with its holder", "[unit][dir_lock]") {
  const fs::path d = scratch("lock");
  {
    DirLock first(d.string(), "csph run");
    REQUIRE(first.held());
    // A second open file description conflicts even within one process, as another process would.
    CHECK_THROWS_WITH(DirLock(d.string(), "csph run"),
                      Catch::Contains("in use by process " + std::to_string(getpid()) + " (csph run)"));
  }
  DirLock again(d.string(), "csph render");  // released when the first went away
  CHECK(again.held());
  CHECK(empty_but_lock((d / "vtp").string()));
  fs::remove(d / "vtp");
  CHECK(empty_but_lock(d.string()));
  again.abandon();  // the lock file was the first's: it stays
  CHECK(fs::exists(d / kLockFileName));
  const fs::path fresh = scratch("lock_fresh");
  DirLock mine(fresh.string(), "csph run");
  mine.abandon();  // created by this lock: removed
  CHECK(!fs::exists(fresh / kLockFileName));
}
