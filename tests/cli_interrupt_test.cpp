// Interrupted runs of `meshq compute`: a SIGTERM or SIGINT while the output is being produced must
// leave no temporary file behind (the handler unlinks it and re-raises, so the run still ends as
// killed by the signal), and a run finds and removes the stale temporary files of its own output
// that a killed run (SIGKILL) left — only those whose process is gone.

#include "cli_test_helpers.h"

#include <chrono>
#include <csignal>
#include <thread>

namespace meshq_cli_test {
namespace {

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// Entries of the directory whose name starts with `prefix`.
std::vector<std::string> entriesStartingWith(const TempDir& dir, const std::string& prefix) {
  std::vector<std::string> found;
  for (const std::string& name : dir.entries()) {
    if (startsWith(name, prefix)) found.push_back(name);
  }
  return found;
}

class CliInterrupt : public ::testing::TestWithParam<int> {
protected:
  TempDir dir;
};

// A long compute on a generated torus; the signal is sent once its temporary output exists, i.e.
// in the middle of the run, and the run must end killed by that signal with nothing left behind.
TEST_P(CliInterrupt, SignalDuringComputeRemovesTheTemporaryOutput) {
  const int signalNumber = GetParam();
  const std::string mesh = dir.path("torus.obj");
  writeObj(mesh, meshq_test::torus(3., 1., 600, 300)); // 360,000 triangles
  const std::string output = dir.path("ops.json");
  pid_t pid = startCli({"compute", mesh, "-q",
                        "cotanLaplacian,vertexGalerkinMassMatrix,vertexConnectionLaplacian,crouzeixRaviartLaplacian,"
                        "faceConnectionLaplacian,d0,d1,hodge1,cotanLaplacian",
                        "-o", output, "--quiet"},
                       dir.path("stdout"), dir.path("stderr"));
  const std::string temporary = ".ops.json.meshq-" + std::to_string(pid) + ".tmp";
  bool seen = false;
  int status = 0;
  bool exited = false;
  for (int i = 0; i < 60000 && !seen; i++) { // up to a minute on a loaded machine
    seen = fs::exists(dir.path(temporary));
    if (!seen) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  ASSERT_FALSE(exited) << "the run ended before its temporary output appeared: " << readFile(dir.path("stderr"));
  ASSERT_TRUE(seen);
  std::this_thread::sleep_for(std::chrono::milliseconds(50)); // into the computation
  ASSERT_EQ(kill(pid, signalNumber), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  if (WIFEXITED(status)) {
    ADD_FAILURE() << "the run finished (exit " << WEXITSTATUS(status) << ") before the signal arrived; the test "
                  << "needs a longer computation";
  } else {
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), signalNumber); // re-raised: the parent sees the signal, not an exit status
  }
  EXPECT_FALSE(fs::exists(dir.path(temporary))) << temporary << " was left behind";
  EXPECT_FALSE(fs::exists(output));
  EXPECT_TRUE(entriesStartingWith(dir, ".ops.json").empty());
}

INSTANTIATE_TEST_SUITE_P(TermAndInt, CliInterrupt, ::testing::Values(SIGTERM, SIGINT));

// The pid of a process that has ended (and been reaped).
pid_t finishedProcessId(const TempDir& dir) {
  pid_t pid = startCli({"--version"}, dir.path("stdout"), dir.path("stderr"));
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

TEST(CliStaleTemporaries, ARunRemovesDeadRunsTemporariesOfItsOutputOnly) {
  TempDir dir;
  writeObj(dir.path("tet.obj"), meshq_test::tetrahedron());
  const pid_t dead = finishedProcessId(dir);
  ASSERT_NE(kill(dead, 0), 0); // gone
  const std::string stale = ".areas.csv.meshq-" + std::to_string(dead) + ".tmp";
  const std::string alive = ".areas.csv.meshq-" + std::to_string(getpid()) + ".tmp"; // this test process
  const std::string otherOutput = ".lengths.csv.meshq-" + std::to_string(dead) + ".tmp";
  const std::string notOurs = ".areas.csv.meshq-notapid.tmp";
  for (const std::string& name : {stale, alive, otherOutput, notOurs}) std::ofstream(dir.path(name)) << "partial";

  ASSERT_TRUE(succeeded(runCli({"compute", dir.path("tet.obj"), "-q", "faceAreas", "-o", dir.path("areas.csv"),
                                "--quiet"})));
  EXPECT_FALSE(fs::exists(dir.path(stale))) << "the dead run's temporary file is still there";
  EXPECT_TRUE(fs::exists(dir.path(alive))) << "a live process's temporary file was removed";
  EXPECT_TRUE(fs::exists(dir.path(otherOutput))) << "another output's temporary file was removed";
  EXPECT_TRUE(fs::exists(dir.path(notOurs)));
  EXPECT_EQ(parseCsv(readFile(dir.path("areas.csv"))).rows.size(), 4u);
}

} // namespace
} // namespace meshq_cli_test
