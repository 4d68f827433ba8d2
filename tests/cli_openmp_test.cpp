// The meshq command waits passively for OpenMP work unless the user chose a policy
// (src/cli/openmp_wait_policy.cpp). Checked through the runtime's own report of the policy it
// uses: with OMP_DISPLAY_ENV=true, the OpenMP runtime prints its settings to stderr at start-up.

#include "cli_test_helpers.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

using namespace meshq_cli_test;

namespace {

// Sets (or, for nullopt, removes) an environment variable for the lifetime of the object; the
// child processes runCli starts inherit this process's environment.
class ScopedEnv {
public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      setenv(name, value->c_str(), 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

private:
  const char* name_;
  std::optional<std::string> old_;
};

// The value of `name = '...'` in the runtime's settings report, or "" if it is not there.
std::string reportedSetting(const std::string& report, const std::string& name) {
  size_t at = report.find(name + " = '");
  if (at == std::string::npos) return "";
  at += name.size() + 4;
  return report.substr(at, report.find('\'', at) - at);
}

} // namespace

TEST(CliOpenMP, WaitsPassivelyUnlessTheUserSetAPolicy) {
  ScopedEnv display("OMP_DISPLAY_ENV", "true");
  ScopedEnv spinCount("GOMP_SPINCOUNT", std::nullopt);
  {
    ScopedEnv policy("OMP_WAIT_POLICY", std::nullopt);
    CliResult r = runCli({"--version"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(reportedSetting(r.err, "OMP_WAIT_POLICY"), "PASSIVE") << r.err;
  }
  {
    ScopedEnv policy("OMP_WAIT_POLICY", "ACTIVE");
    CliResult r = runCli({"--version"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(reportedSetting(r.err, "OMP_WAIT_POLICY"), "ACTIVE") << r.err;
  }
}
