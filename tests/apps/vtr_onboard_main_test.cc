// apps/onboard/vtr_onboard_main.cc: the vtr-onboard program's bad input - every case exits 2
// (bad command line or configuration) with a message naming what was wrong, before any socket is
// opened.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "onboard/onboard_config.h"
#include "tests/test_support.h"

namespace vtr {
namespace vtr_onboard_main_test {

const std::string kOnboard = VTR_ONBOARD_BINARY;

// Writes `text` to DIR/NAME; the path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Runs vtr-onboard with `args` (stdin closed, stderr into *output); the exit status.
int run_onboard_program(const std::string& args, std::string* output) {
  return test::run_shell(kOnboard + " " + args + " 2>&1 </dev/null", output);
}

TEST(VtrOnboardMain, MissingConfigIsExitTwo) {
  std::string out;
  EXPECT_EQ(run_onboard_program("", &out), 2);
  EXPECT_NE(out.find("--config"), std::string::npos) << out;
}

TEST(VtrOnboardMain, AFileThatDoesNotExistIsExitTwo) {
  const std::string dir = test::make_temp_dir("vtr_onboard_main_missing");
  std::string out;
  EXPECT_EQ(run_onboard_program("--config " + dir + "/no-such-onboard.json", &out), 2);
  EXPECT_NE(out.find("cannot read " + dir + "/no-such-onboard.json"), std::string::npos) << out;
}

TEST(VtrOnboardMain, AnUnknownKeyIsExitTwoNamingTheFileAndTheKeyPath) {
  const std::string dir = test::make_temp_dir("vtr_onboard_main_unknown");
  std::string json = onboard_config_json(OnboardConfig{});
  const std::size_t vehicle = json.find("\"vehicle\"");
  ASSERT_NE(vehicle, std::string::npos) << json;
  const std::size_t brace = json.find('{', vehicle);
  ASSERT_NE(brace, std::string::npos);
  json.insert(brace + 1, "\"bauds\": 9600, ");  // a misspelt vehicle.baud
  ASSERT_NO_THROW(parse_onboard_config(onboard_config_json(OnboardConfig{}), "x"));
  const std::string path = write_file(dir, "onboard.json", json);
  std::string out;
  EXPECT_EQ(run_onboard_program("--config " + path, &out), 2);
  EXPECT_NE(out.find(path + ": vehicle.bauds: unknown key"), std::string::npos) << out;
}

TEST(VtrOnboardMain, ABadCameraAddressIsExitTwo) {
  const std::string dir = test::make_temp_dir("vtr_onboard_main_camera");
  const std::string path = write_file(dir, "onboard.json", onboard_config_json(OnboardConfig{}));
  for (const std::string bad :
       {"nonsense:99999", "127.0.0.1:", ":4950", "host:12ab", "garbage", "999.0.0.1:4950"}) {
    std::string out;
    EXPECT_EQ(run_onboard_program("--config " + path + " --camera " + bad, &out), 2) << bad;
    EXPECT_NE(out.find("--camera: expected ADDRESS[:PORT], got '" + bad + "'"), std::string::npos)
        << out;
  }
  std::string out;
  EXPECT_EQ(run_onboard_program("--config " + path + " --clock sometimes", &out), 2);
  EXPECT_EQ(run_onboard_program("--config " + path + " --vehicle 10.0.0.1:0", &out), 2);
  EXPECT_NE(out.find("--vehicle: expected ADDRESS[:PORT], got '10.0.0.1:0'"), std::string::npos)
      << out;
}

}  // namespace vtr_onboard_main_test
}  // namespace vtr
