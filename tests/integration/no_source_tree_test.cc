// vtr without its source tree (issue 15): a copy of the binary, with the source tree (and the
// build tree, when it lies inside) hidden under an empty tmpfs in a private mount namespace,
// still runs every shipped scenario and names them "(shipped)" in its messages. Mounting needs
// root and unshare(1); elsewhere the test is skipped with a message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/shipped_scenarios.h"
#include "tests/test_support.h"

namespace vtr {
namespace no_source_tree_test {

namespace fs = std::filesystem;

TEST(NoSourceTree, EveryShippedScenarioRunsFromACopyOfTheBinary) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a tmpfs over the source tree";
  if (test::run_shell("unshare -m true 2>/dev/null") != 0)
    GTEST_SKIP() << "unshare -m (a private mount namespace) is not permitted here";
  const std::string dir = test::make_temp_dir("no-source-tree");
  const std::string source = VTR_SOURCE_DIR;
  ASSERT_NE(dir.rfind(source, 0), 0u) << "the temporary folder lies inside the source tree";
  fs::copy_file(VTR_BINARY, dir + "/vtr");
  fs::copy_file(VTR_ONBOARD_BINARY, dir + "/vtr-onboard");
  std::ofstream script(dir + "/script.sh");
  script << "set -e\n";
  // Under the sanitizers, LeakSanitizer reads its suppressions from the source tree: a copy.
  const std::string suppressions = source + "/tests/sanitizers/lsan.supp";
  if (const char* lsan = std::getenv("LSAN_OPTIONS")) {
    std::string options = lsan;
    const std::size_t at = options.find(suppressions);
    if (at != std::string::npos) {
      fs::copy_file(suppressions, dir + "/lsan.supp");
      options.replace(at, suppressions.size(), dir + "/lsan.supp");
    }
    script << "export LSAN_OPTIONS='" << options << "'\n";
  }
  script << "mount -t tmpfs none '" << source << "'\n"
         << "test ! -e '" << source << "/scenarios'\ncd '" << dir << "'\n";
  for (const ShippedScenario& s : shipped_scenarios()) {
    const std::string name = s.name;
    if (name != "ground_test_sil") {
      script << "./vtr run " << name << " --set duration_s=0.1 --out runs/" << name
             << " >/dev/null 2>runs_" << name << ".log\n";
      continue;
    }
    // The SIL scenario runs as its pair: vtr, then vtr-onboard on the onboard.json it writes.
    script << "./vtr run " << name
           << " --set duration_s=0.1 --set sensors.lidar.bridge.camera_port=0"
           << " --set pipelines.ground_test.flight_code.vehicle_port=0 --out runs/" << name
           << " >/dev/null 2>runs_" << name << ".log &\n"
           << "for i in $(seq 1200); do [ -f runs/" << name
           << "/onboard.json ] && break; sleep 0.1; done\n"
           << "./vtr-onboard --config runs/" << name << "/onboard.json 2>onboard.log\nwait $!\n";
  }
  // The resolved scenario names its meshes as shipped files, so it reruns anywhere.
  script << "./vtr run runs/mesh_drop/scenario.resolved.yaml --out rerun >/dev/null 2>rerun.log\n"
         << "set +e\n./vtr validate ground_test_fov30 --set physics.dt_s=0.003 2>error.txt\n"
         << "echo $? > error_code.txt\n";
  script.close();
  std::string out;
  ASSERT_EQ(test::run_shell("unshare -m sh '" + dir + "/script.sh' 2>&1", &out), 0) << out;
  for (const ShippedScenario& s : shipped_scenarios()) {
    SCOPED_TRACE(s.name);
    const std::string summary = test::read_file(dir + "/runs/" + s.name + "/summary.json");
    ASSERT_FALSE(summary.empty()) << test::read_file(dir + "/runs_" + s.name + ".log");
    EXPECT_EQ(nlohmann::json::parse(summary)["outcome"], "ok");
  }
  const std::string resolved = test::read_file(dir + "/runs/mesh_drop/scenario.resolved.yaml");
  EXPECT_NE(resolved.find("\"shipped:models/assets/ramp.obj\""), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find(source), std::string::npos) << resolved;
  EXPECT_FALSE(test::read_file(dir + "/rerun/summary.json").empty())
      << test::read_file(dir + "/rerun.log");
  EXPECT_EQ(test::read_file(dir + "/error_code.txt"), "2\n");
  const std::string error = test::read_file(dir + "/error.txt");
  EXPECT_NE(error.find("ground_test_fov30.yaml (shipped):"), std::string::npos) << error;
  EXPECT_EQ(error.find(source), std::string::npos) << error;
}

}  // namespace no_source_tree_test
}  // namespace vtr
