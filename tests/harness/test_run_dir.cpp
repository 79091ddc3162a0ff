// The run directory's lock: one run or merge alone, the shards of one experiment together, and a lock file
// left by a process that is gone blocks nothing. Two locks in one process conflict as two processes' do
// (flock(2) locks belong to open file descriptions).
#include <catch2/catch.hpp>

#include <unistd.h>

#include "core/error.hpp"
#include "harness/run_dir.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using plga::harness::RunDirLock;
using plga::harness::RunDirUse;
namespace fs = std::filesystem;

namespace {
RunDirUse run(const std::string& sha = "a", int shard = 1, int shards = 1) { return {"run", "x", sha, shard, shards}; }

// the message of the UserError `f` throws, "" when it throws none
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const plga::UserError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("run directory lock: one holder alone, the others refused naming it") {
  const fs::path dir = plga::test::temp_dir("lock") / "runs" / "out";
  {
    const RunDirLock held(dir, run());
    REQUIRE(held.fd() >= 0);
    REQUIRE(held.unsupported().empty());
    REQUIRE(fs::exists(dir / ".lock"));
    const std::string start = dir.string() + " is in use by another plga-bench run (pid " + std::to_string(::getpid()) +
                              " on " + plga::host_name() + ", started ";
    const std::string end = "); wait for it or choose another --out";
    for (const RunDirUse& use : {run(), run("b"), run("a", 1, 2), RunDirUse{"merge", "", "", 1, 1}}) {
      const std::string why = refusal([&] { const RunDirLock again(dir, use); });
      REQUIRE_THAT(why, StartsWith(start) && Contains(end));
    }
    REQUIRE(fs::exists(dir / ".lock"));  // a refused process leaves the holder's file as it was
  }
  REQUIRE_FALSE(fs::exists(dir / ".lock"));  // the holder removes it when it ends
  const RunDirLock later(dir, run("b"));
  REQUIRE(later.fd() >= 0);
}

TEST_CASE("run directory lock: shards of one experiment share it, nothing else does") {
  const fs::path dir = plga::test::temp_dir("lock-shards");
  {
    const RunDirLock first(dir, run("a", 1, 4));
    const RunDirLock second(dir, run("a", 2, 4));  // the same experiment and N: together
    REQUIRE(second.fd() >= 0);
    const std::string other = refusal([&] { const RunDirLock lock(dir, run("b", 3, 4)); });
    REQUIRE_THAT(other, Contains("is in use by another plga-bench run (pid ") &&
                            Contains("; it runs shard 1/4 of experiment 'x', and only shards of one experiment with "
                                     "the same settings and the same N share a directory); wait for it"));
    REQUIRE_THAT(refusal([&] { const RunDirLock lock(dir, run("a", 3, 8)); }), Contains("it runs shard 1/4"));
    REQUIRE_THAT(refusal([&] { const RunDirLock lock(dir, run("a")); }), Contains("is in use by"));
  }
  REQUIRE_FALSE(fs::exists(dir / ".lock"));  // the last shard out removes it
  const RunDirLock whole(dir, run());
  REQUIRE(whole.fd() >= 0);
}

TEST_CASE("run directory lock: a dead holder's file blocks nothing, and a refused run leaves no directory") {
  const fs::path dir = plga::test::temp_dir("lock-stale");
  fs::create_directories(dir / "out");
  plga::test::write_file(dir / "out" / ".lock", "{\"pid\": 2147483647, \"host\": \"gone\"}\ngarbage");
  {
    const RunDirLock lock(dir / "out", run());
    REQUIRE(lock.fd() >= 0);
    REQUIRE_THAT(plga::test::read_file(dir / "out" / ".lock"),
                 StartsWith("{") && Contains("\"pid\":" + std::to_string(::getpid()) + ","));  // its line only
    REQUIRE_THAT(plga::test::read_file(dir / "out" / ".lock"), !Contains("garbage"));
  }
  REQUIRE_FALSE(fs::exists(dir / "out" / ".lock"));
  REQUIRE(fs::is_directory(dir / "out"));  // it was there before: it stays

  // a run refused after taking the lock removes the directories it made, when they are still empty
  const fs::path fresh = dir / "new" / "out";
  REQUIRE(refusal([&] {
            const RunDirLock lock(fresh, run());
            throw plga::UserError("refused");
          }) == "refused");
  REQUIRE_FALSE(fs::exists(dir / "new"));
}
