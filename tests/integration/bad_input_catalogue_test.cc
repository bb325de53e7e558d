// The bad-input catalogue (issue 15 item 11): every class of bad input a careful or careless user
// was seen to give vtr, over YAML, values, meshes, the command line, sweeps, datasets, reports
// and collect. Each row is run by the real `vtr` in a fresh directory that is also its working
// directory, and must end with the expected exit code, a message holding the expected text (the
// file:line:col and key where they apply) and the directory exactly as it was: nothing written,
// nothing removed.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace vtr {
namespace bad_input_catalogue_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;

using Files = std::vector<std::pair<std::string, std::string>>;

struct BadInput {
  std::string name;     ///< the class of bad input
  Files files;          ///< written into the fresh directory first
  std::string args;     ///< vtr's arguments, run in that directory
  int exit_code;        ///< expected exit status
  std::string message;  ///< must appear in stderr
  std::function<void(const std::string& dir)> prepare = nullptr;  ///< more set-up, if any
};

// A valid scenario: one ball, ten steps. Rows append to it or replace lines of it.
const std::string kBase =
    "name: base\n"                            // line 1
    "duration_s: 0.01\n"                      // line 2
    "entities:\n"                             // line 3
    "  - name: ball\n"                        // line 4
    "    shape: {sphere: {radius_m: 0.1}}\n"  // line 5
    "    pose: {xyz_m: [0, 0, 1]}\n"          // line 6
    "    mass_kg: 1\n";                       // line 7

// kBase with a lidar on a ground robot (for mounts and datasets).
const std::string kRobot =
    "name: robot\n"
    "duration_s: 0.2\n"
    "entities:\n"
    "  - name: floor\n"
    "    shape: {plane: {}}\n"
    "  - name: robot\n"
    "    model: ground_robot\n"
    "sensors:\n"
    "  - name: lidar\n"
    "    type: flash_lidar\n"
    "    mount: {entity: robot/head}\n"
    "    resolution: [16, 16]\n";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("catalogue: no '" + from + "' to replace");
  return text.replace(at, from.size(), to);
}

// One triangle, as a glTF whose buffer is embedded (36 bytes of float32 VEC3).
const std::string kTriangleData =
    "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";

std::string gltf(const std::string& nodes, const std::string& accessor_count = "3",
                 const std::string& uri = kTriangleData, const std::string& scene_nodes = "[0]") {
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": )" + scene_nodes +
         R"(}], "nodes": )" + nodes +
         R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
         accessor_count + R"(, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "buffers": [{"byteLength": 36, "uri": ")" +
         uri + R"("}]})";
}

std::string mesh_scenario(const std::string& file) {
  return "name: m\nduration_s: 0.01\nentities:\n  - name: thing\n    shape: {mesh: {file: " + file +
         "}}\n";
}

// Relative path -> contents of every file below `dir`.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(entry.path(), dir).string();
    files[rel] = entry.is_regular_file() ? test::read_file(entry.path().string()) : "(dir)";
  }
  return files;
}

// Template directories made once by real runs: a finished run and a finished sweep.
struct Templates {
  std::string run_dir, sweep_dir;
};

const Templates& templates() {
  static const Templates t = [] {
    Templates made;
    const std::string root = test::make_temp_dir("catalogue-templates");
    std::ofstream(root + "/base.yaml") << kBase;
    std::ofstream(root + "/sw.yaml")
        << "name: sw\nscenario: base.yaml\ngrid:\n  entities.ball.mass_kg: [1, 2]\n";
    made.run_dir = root + "/run";
    made.sweep_dir = root + "/sweep";
    if (test::run_shell("cd " + root + " && " + kVtr +
                        " run base.yaml --out run >/dev/null 2>&1") != 0 ||
        test::run_shell("cd " + root + " && " + kVtr +
                        " sweep sw.yaml --out sweep >/dev/null 2>&1") != 0)
      throw std::runtime_error("catalogue: the template run or sweep failed");
    return made;
  }();
  return t;
}

void copy_into(const std::string& from, const std::string& to) {
  fs::copy(from, to, fs::copy_options::recursive);
}

void edit_json(const std::string& file, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(test::read_file(file));
  edit(j);
  std::ofstream(file) << j.dump(1);
}

void check_rows(const std::string& area, const std::vector<BadInput>& rows) {
  int n = 0;
  for (const BadInput& row : rows) {
    SCOPED_TRACE(area + " #" + std::to_string(n) + ": " + row.name);
    const std::string dir = test::make_temp_dir("catalogue-" + area + "-" + std::to_string(n++));
    for (const auto& [name, text] : row.files) {
      fs::create_directories(fs::path(dir + "/" + name).parent_path());
      std::ofstream(dir + "/" + name, std::ios::binary) << text;
    }
    if (row.prepare) row.prepare(dir);
    const auto before = snapshot(dir);
    std::string err;
    const int code = test::run_shell(
        "cd " + dir + " && " + kVtr + " " + row.args + " 2>&1 >/dev/null </dev/null", &err);
    EXPECT_EQ(code, row.exit_code) << row.args << "\n" << err;
    EXPECT_NE(err.find(row.message), std::string::npos)
        << row.args << "\nexpected: " << row.message << "\ngot: " << err;
    EXPECT_EQ(err.find("terminate called"), std::string::npos) << err;
    EXPECT_EQ(err.find("what():"), std::string::npos) << err;
    const auto after = snapshot(dir);
    EXPECT_TRUE(before == after) << row.args << ": the directory changed (" << after.size()
                                 << " entries after, " << before.size() << " before)";
  }
}

std::vector<BadInput> yaml_rows() {
  return {
      {"syntax error",
       {{"s.yaml", "name: x\nentities: [1, 2\n"}},
       "validate s.yaml",
       2,
       "s.yaml:3:1: YAML syntax error"},
      {"a tab where indentation belongs",
       {{"s.yaml", "name: x\nphysics:\n\tdt_s: 0.01\n"}},
       "validate s.yaml",
       2,
       "s.yaml:3:"},
      {"a second document",
       {{"s.yaml", kBase + "---\nname: y\n"}},
       "validate s.yaml",
       2,
       "s.yaml:9:1: a second YAML document starts here"},
      {"an unknown tag",
       {{"s.yaml", replace(kBase, "name: base", "name: !secret base")}},
       "validate s.yaml",
       2,
       "s.yaml:1:7: YAML tag '!secret' is not supported"},
      {"a standard tag",
       {{"s.yaml", replace(kBase, "0.01", "!!float 0.01")}},
       "validate s.yaml",
       2,
       "s.yaml:2:13: YAML tag 'tag:yaml.org,2002:float'"},
      {"an unterminated double-quoted string",
       {{"s.yaml", "name: x\ndescription: \"no end\nduration_s: 1\n"}},
       "run s.yaml",
       2,
       "s.yaml:2:14: unterminated quoted string"},
      {"an unterminated single-quoted string",
       {{"s.yaml", "name: 'x\nduration_s: 1\n"}},
       "validate s.yaml",
       2,
       "s.yaml:1:7: unterminated quoted string"},
      {"text that is not UTF-8",
       {{"s.yaml", replace(kBase, "name: base\n", "name: base\ndescription: caf\xE9\n")}},
       "run s.yaml",
       2,
       "s.yaml:2:17: the file is not UTF-8 text"},
      {"an alias bomb",
       {{"s.yaml",
         [] {
           std::string b = "name: x\nduration_s: 0.01\nx0: &a0 [q, q, q, q, q, q, q, q, q, q]\n";
           for (int k = 1; k <= 8; ++k) {
             std::string p = "*a" + std::to_string(k - 1);
             b += "x" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + p;
             for (int i = 1; i < 10; ++i) b += ", " + p;
             b += "]\n";
           }
           return b;
         }()}},
       "validate s.yaml",
       2,
       "the document expands to more than 20000000 nodes"},
      {"a list at the top", {{"s.yaml", "- name: x\n"}}, "validate s.yaml", 2, "s.yaml:1:1:"},
      {"a stray comma before any node (yaml-cpp's LoadAll never returned)",
       {{"s.yaml", ",1ngt"}},
       "validate s.yaml",
       2,
       "s.yaml:1:1: YAML syntax error: the text cannot be read past this point"},
      {"an unknown top-level key",
       {{"s.yaml", kBase + "phisics: {dt_s: 0.01}\n"}},
       "validate s.yaml",
       2,
       "s.yaml:8:1: phisics: unknown key 'phisics' (did you mean 'physics'?)"},
      {"a mapping where a number belongs",
       {{"s.yaml", replace(kBase, "0.01", "{a: 1}")}},
       "validate s.yaml",
       2,
       "s.yaml:2:13: duration_s:"},
      {"an empty file", {{"s.yaml", ""}}, "validate s.yaml", 2, "s.yaml"},
  };
}

std::vector<BadInput> values_rows() {
  return {
      {"Dryden turbulence with no mean airspeed (no wind, no tanker)",
       {{"s.yaml", kBase + "environment:\n  turbulence: {model: dryden}\n"}},
       "run s.yaml",
       2,
       "s.yaml:9:23: environment.turbulence.model: Dryden turbulence is carried by the mean "
       "airspeed, which is 0 m/s here"},
      {"an error in a shipped scenario names it as shipped",
       {},
       "validate ground_test_fov30 --set physics.dt_s=0.003",
       2,
       "ground_test_fov30.yaml (shipped):43:14: sensors.lidar.rate_hz: must divide the physics "
       "rate"},
      {"duration past 1e12 steps",
       {{"s.yaml", replace(kBase, "0.01", "1e19")}},
       "run s.yaml",
       2,
       "s.yaml:2:13: duration_s: must be at most 1e12 physics steps"},
      {"duration under one step",
       {{"s.yaml", replace(kBase, "0.01", "1e-9")}},
       "run s.yaml",
       2,
       "duration_s: must be at least one physics step"},
      {"duration not a whole number of steps",
       {{"s.yaml", replace(kBase, "0.01", "0.0111")}},
       "run s.yaml",
       2,
       "duration_s: must be a whole number of physics.dt_s steps"},
      {"dt_s 1e-300",
       {{"s.yaml", kBase + "physics: {dt_s: 1e-300}\n"}},
       "run s.yaml",
       2,
       "s.yaml:8:17: physics.dt_s: must be within [1e-6, 1] seconds"},
      {"a NaN value",
       {{"s.yaml", replace(kBase, "mass_kg: 1", "mass_kg: .nan")}},
       "run s.yaml",
       2,
       "s.yaml:7:14: entities.ball.mass_kg:"},
      {"an infinite value",
       {{"s.yaml", replace(kBase, "radius_m: 0.1", "radius_m: .inf")}},
       "run s.yaml",
       2,
       "s.yaml:5:32: entities.ball.shape.sphere.radius_m: expected a finite number, got '.inf'"},
      {"text where a number belongs",
       {{"s.yaml", replace(kBase, "mass_kg: 1", "mass_kg: one")}},
       "run s.yaml",
       2,
       "s.yaml:7:14: entities.ball.mass_kg:"},
      {"a negative mass",
       {{"s.yaml", replace(kBase, "mass_kg: 1", "mass_kg: -1")}},
       "run s.yaml",
       2,
       "entities.ball.mass_kg: must be >= 0"},
      {"a vector of two",
       {{"s.yaml", replace(kBase, "[0, 0, 1]", "[0, 1]")}},
       "run s.yaml",
       2,
       "s.yaml:6:19: entities.ball.pose.xyz_m:"},
      {"a negative seed in the file",
       {{"s.yaml", kBase + "seed: -1\n"}},
       "run s.yaml",
       2,
       "s.yaml:8:7: seed:"},
      {"a seed past 2^64 in the file",
       {{"s.yaml", kBase + "seed: 18446744073709551616\n"}},
       "run s.yaml",
       2,
       "s.yaml:8:7: seed:"},
      {"a duplicate entity name",
       {{"s.yaml", kBase + "  - name: ball\n    shape: {box: {size_m: [1, 1, 1]}}\n"}},
       "validate s.yaml",
       2,
       "s.yaml:8:11: entities.ball.name: duplicate entity name 'ball'"},
      {"a name with a slash",
       {{"s.yaml", replace(kBase, "name: ball", "name: a/b")}},
       "validate s.yaml",
       2,
       "names may hold only letters, digits, '_' and '-'"},
      {"an unknown material",
       {{"s.yaml", kBase + "    material: steel\n"}},
       "validate s.yaml",
       2,
       "s.yaml:8:15:"},
      {"an unknown shape",
       {{"s.yaml", replace(kBase, "sphere: {radius_m: 0.1}", "cone: {}")}},
       "validate s.yaml",
       2,
       "s.yaml:5:"},
      {"both shape and model",
       {{"s.yaml", kBase + "    model: ground_robot\n"}},
       "validate s.yaml",
       2,
       "an entity needs exactly one of 'shape' or 'model'"},
      {"an unknown model",
       {{"s.yaml", replace(kRobot, "model: ground_robot", "model: tank")}},
       "validate s.yaml",
       2,
       "s.yaml:7:12: entities.robot.model: unknown model 'tank'"},
      {"an unknown sensor type",
       {{"s.yaml", replace(kRobot, "type: flash_lidar", "type: sonar")}},
       "validate s.yaml",
       2,
       "s.yaml:10:11:"},
      {"a mount on an unknown entity",
       {{"s.yaml", replace(kRobot, "robot/head", "rover/head")}},
       "validate s.yaml",
       2,
       "sensors.lidar.mount.entity: unknown entity 'rover'"},
      {"a mount on a model without a part",
       {{"s.yaml", replace(kRobot, "robot/head", "robot")}},
       "validate s.yaml",
       2,
       "s.yaml:11:21: sensors.lidar.mount.entity: entity 'robot' is a model (ground_robot)"},
      {"a mount on a shape with a part",
       {{"s.yaml", replace(kRobot, "robot/head", "floor/top")}},
       "validate s.yaml",
       2,
       "entity 'floor' is a single shape and has no parts"},
      {"a mount on a part the model does not have",
       {{"s.yaml", replace(kRobot, "robot/head", "robot/haed")}},
       "run s.yaml --out out",
       2,
       "s.yaml:11:21: sensors.lidar.mount.entity: entity 'robot' (ground_robot) has no part "
       "'haed' (did you mean 'robot/head'?); its parts: base, turret, head"},
      {"a field of view past 170 degrees",
       {{"s.yaml", kRobot + "    fov_deg: 200\n"}},
       "validate s.yaml",
       2,
       "s.yaml:13:14: sensors.lidar.fov_deg: field of view must be within (0, 170) degrees"},
      {"a resolution of zero",
       {{"s.yaml", replace(kRobot, "[16, 16]", "[0, 16]")}},
       "validate s.yaml",
       2,
       "s.yaml:12:17: sensors.lidar.resolution:"},
      {"a resolution past the frame budget",
       {{"s.yaml", replace(kRobot, "[16, 16]", "[8192, 16]")}},
       "validate s.yaml",
       2,
       "sensors.lidar.resolution:"},
      {"a rate that does not divide the physics rate",
       {{"s.yaml", kRobot + "    rate_hz: 33\n"}},
       "validate s.yaml",
       2,
       "sensors.lidar.rate_hz:"},
      {"an unknown sensor key",
       {{"s.yaml", kRobot + "    fov: 30\n"}},
       "validate s.yaml",
       2,
       "s.yaml:13:5: sensors.lidar.fov: unknown key 'fov'"},
  };
}

std::vector<BadInput> meshes_rows() {
  // 40 nodes, each with the next two as children: about 1.6^40 instances of the last.
  std::string dag = "[";
  for (int i = 0; i < 40; ++i) {
    dag += std::string(i ? ", " : "") + "{\"mesh\": 0";
    if (i + 2 < 40)
      dag += ", \"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 2) + "]";
    dag += "}";
  }
  dag += "]";
  return {
      {"a missing mesh file",
       {{"s.yaml", mesh_scenario("none.obj")}},
       "validate s.yaml",
       2,
       "s.yaml:5:26: entities.thing.shape.mesh.file: mesh file not found"},
      {"a directory as a mesh",
       {{"s.yaml", mesh_scenario("d")}, {"d/x", ""}},
       "validate s.yaml",
       2,
       "mesh path is not a regular file"},
      {"a glTF with a NaN vertex",
       {{"s.yaml", mesh_scenario("m.gltf")},
        {"m.gltf", gltf("[{\"mesh\": 0}]", "3",
                        "data:application/octet-stream;base64,"
                        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAMB/AAAAAAAAgD8AAAAA")}},
       "validate s.yaml",
       2,
       "s.yaml:5:26: entities.thing.shape.mesh.file: vertex 1 is not finite (nan, nan, nan)"},
      {"an OBJ with an infinite vertex",
       {{"s.yaml", mesh_scenario("m.obj")}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n"}},
       "validate s.yaml",
       2,
       "vertex 2 is not finite"},
      {"an OBJ without faces",
       {{"s.yaml", mesh_scenario("m.obj")}, {"m.obj", "v 0 0 0\n"}},
       "validate s.yaml",
       2,
       "s.yaml:5:26: entities.thing.shape.mesh.file: cannot read mesh"},
      {"garbage bytes as a GLB",
       {{"s.yaml", mesh_scenario("m.glb")}, {"m.glb", std::string("glTF\x02\0\0\0\xff\xff", 10)}},
       "validate s.yaml",
       2,
       "s.yaml:5:26: entities.thing.shape.mesh.file: cannot read glTF: Too short data"},
      {"glTF that is not JSON",
       {{"s.yaml", mesh_scenario("m.gltf")}, {"m.gltf", "{nodes: ["}},
       "validate s.yaml",
       2,
       "cannot read glTF: the JSON is malformed: parse error at line 1, column 3"},
      {"a glTF accessor count that overflows",
       {{"s.yaml", mesh_scenario("m.gltf")},
        {"m.gltf", gltf("[{\"mesh\": 0}]", "1537228672809129302")}},
       "validate s.yaml",
       2,
       "glTF accessor 0 (count 1537228672809129302) reads past the end of its bufferView"},
      {"a glTF whose nodes form an exponential DAG",
       {{"s.yaml", mesh_scenario("m.gltf")}, {"m.gltf", gltf(dag)}},
       "validate s.yaml",
       2,
       "glTF scene expands to more than 1000000 node instances"},
      {"a glTF node cycle",
       {{"s.yaml", mesh_scenario("m.gltf")},
        {"m.gltf", gltf("[{\"mesh\": 0, \"children\": [0]}]")}},
       "validate s.yaml",
       2,
       "glTF node hierarchy is invalid"},
      {"a glTF buffer above its folder",
       {{"s.yaml", mesh_scenario("sub/m.gltf")},
        {"sub/m.gltf", gltf("[{\"mesh\": 0}]", "3", "../outside.bin")},
        {"outside.bin", std::string(36, '\0')}},
       "validate s.yaml",
       2,
       "glTF buffers[0] URI '../outside.bin' is absolute or leaves"},
      {"a percent-encoded way up",
       {{"s.yaml", mesh_scenario("sub/m.gltf")},
        {"sub/m.gltf", gltf("[{\"mesh\": 0}]", "3", "%2e%2e/outside.bin")},
        {"outside.bin", std::string(36, '\0')}},
       "validate s.yaml",
       2,
       "URI '%2e%2e/outside.bin' is absolute or leaves"},
      {"an absolute glTF buffer URI",
       {{"s.yaml", mesh_scenario("m.gltf")},
        {"m.gltf", gltf("[{\"mesh\": 0}]", "3", "/etc/hostname")}},
       "validate s.yaml",
       2,
       "URI '/etc/hostname' is absolute"},
      {"a file: URI",
       {{"s.yaml", mesh_scenario("m.gltf")},
        {"m.gltf", gltf("[{\"mesh\": 0}]", "3", "file:///etc/hostname")}},
       "validate s.yaml",
       2,
       "URI 'file:///etc/hostname' is absolute"},
      {"a glTF scene naming a missing node",
       {{"s.yaml", mesh_scenario("m.gltf")},
        {"m.gltf", gltf("[{\"mesh\": 0}]", "3", kTriangleData, "[5]")}},
       "validate s.yaml",
       2,
       "entities.thing.shape.mesh.file: glTF node hierarchy is invalid"},
  };
}

std::vector<BadInput> cli_rows() {
  const Files base = {{"s.yaml", kBase}};
  return {
      {"an unknown subcommand", {}, "frobnicate", 2, "vtr: error: unknown command 'frobnicate'"},
      {"an unknown option", base, "run s.yaml --bogus", 2, "--bogus"},
      {"no scenario to validate", {}, "validate", 2, "scenario is required"},
      {"a missing scenario file",
       {},
       "run nothing.yaml",
       2,
       "nothing.yaml: scenario file not found"},
      {"/dev/zero as a scenario",
       {},
       "run /dev/zero",
       2,
       "/dev/zero: the scenario file is not a regular file"},
      {"a directory as a scenario",
       {{"d/x", ""}},
       "run d",
       2,
       "d: the scenario file is not a regular file"},
      {"--seed -1", base, "run s.yaml --seed -1", 2,
       "--seed: expected a whole number from 0 to 18446744073709551615"},
      {"--seed 2^64", base, "run s.yaml --seed 18446744073709551616", 2,
       "--seed: expected a whole number"},
      {"--seed in words", base, "run s.yaml --seed one", 2, "--seed: expected a whole number"},
      {"--set without '='", base, "run s.yaml --set duration_s", 2, "--set"},
      {"--set of an unknown key", base, "run s.yaml --set phisics.dt_s=0.01", 2, "phisics"},
      {"--set past the end of a list", base, "run s.yaml --set entities.9.mass_kg=2", 2,
       "s.yaml (--set entities.9.mass_kg=2): entities.9: no list item named '9'"},
      {"--set an index too large for any integer",
       {{"s.yaml", kBase + "physics: {gravity_mps2: [0, 0, -9.8]}\n"}},
       "run s.yaml --set physics.gravity_mps2.99999999999999999999999=2",
       2,
       "is past the end"},
      {"--set a bad value", base, "run s.yaml --set duration_s=abc", 2, "duration_s"},
      {"--out that is a file",
       {{"s.yaml", kBase}, {"f", "x"}},
       "run s.yaml --out f",
       2,
       "--out: is a file, not a directory"},
      {"--out under a file",
       {{"s.yaml", kBase}, {"f", "x"}},
       "run s.yaml --out f/run",
       2,
       "--out: lies under the file"},
      {"--out that cannot be created", base, "run s.yaml --out /proc/vtr-run", 2, "--out"},
      {"--out too long", base, "run s.yaml --out " + std::string(5000, 'd'), 2, "--out"},
      {"--out holding another finished run",
       {},
       "run base.yaml --out r",
       2,
       "--overwrite",
       [](const std::string& dir) {
         std::ofstream(dir + "/base.yaml") << kBase;
         copy_into(templates().run_dir, dir + "/r");
       }},
      {"--out holding files vtr did not write",
       {{"s.yaml", kBase}, {"r/notes.txt", "mine"}},
       "run s.yaml --out r --overwrite",
       2,
       "r: --out: holds 'notes.txt', which is not a file of a vtr run"},
      {"pixels-on-target --fov nan",
       {},
       "pixels-on-target --fov nan --out p",
       2,
       "--fov: expected a number from 0.5 to 170"},
      {"pixels-on-target --fov 0", {}, "pixels-on-target --fov 0 --out p", 2, "--fov"},
      {"describe an unknown type", {}, "describe sonar", 2, "sonar"},
  };
}

std::vector<BadInput> sweeps_rows() {
  const std::string sweep = "name: sw\nscenario: s.yaml\n";
  const auto with = [&](const std::string& sweep_text) {
    return Files{{"s.yaml", kBase}, {"sw.yaml", sweep_text}};
  };
  return {
      {"a missing base scenario",
       {{"sw.yaml", "name: sw\nscenario: none.yaml\n"}},
       "sweep sw.yaml",
       2,
       "sw.yaml:2:11: scenario: scenario file not found"},
      {"a name of '..'", with("name: ..\nscenario: s.yaml\n"), "sweep sw.yaml", 2,
       "sw.yaml:1:7: name: must be one or more of A-Z"},
      {"a name with a slash", with("name: a/b\nscenario: s.yaml\n"), "sweep sw.yaml", 2,
       "name: must be one or more of A-Z"},
      {"no name", with("scenario: s.yaml\n"), "sweep sw.yaml", 2, "name"},
      {"a grid axis that is not a key", with(sweep + "grid:\n  entities.ball.mas_kg: [1, 2]\n"),
       "sweep sw.yaml", 2,
       "sw.yaml:4:25: grid.entities.ball.mas_kg: run 0 (entities.ball.mas_kg=1) is not a valid "
       "scenario"},
      {"a grid value out of bounds", with(sweep + "grid:\n  entities.ball.mass_kg: [1, -2]\n"),
       "sweep sw.yaml", 2, "grid.entities.ball.mass_kg: run 1"},
      {"no axes and an invalid scenario",
       {{"s.yaml", replace(kBase, "mass_kg: 1", "mass_kg: -1")}, {"sw.yaml", sweep}},
       "sweep sw.yaml",
       2,
       "run 0 (the scenario as it is) is not a valid scenario"},
      {"random samples of zero",
       with(sweep +
            "random:\n  samples: 0\n  axes:\n    entities.ball.mass_kg: {uniform: [1, 2]}\n"),
       "sweep sw.yaml", 2, "sw.yaml:4:12: random.samples: must be between 1 and 1000000"},
      {"a million random samples",
       with(sweep +
            "random:\n  samples: 1000000\n  axes:\n    entities.ball.mass_kg: {uniform: [1, 2]}\n"),
       "sweep sw.yaml", 2, "the sweep would plan 1000000 runs, over max_runs = 100000"},
      {"a 10-axis grid of 10 values", with([&] {
         std::string s = sweep + "grid:\n";
         for (const char* axis : {"entities.ball.pose.xyz_m.0", "entities.ball.pose.xyz_m.1",
                                  "entities.ball.pose.xyz_m.2", "entities.ball.pose.rpy_deg.0",
                                  "entities.ball.pose.rpy_deg.1", "entities.ball.pose.rpy_deg.2",
                                  "entities.ball.mass_kg", "entities.ball.shape.sphere.radius_m",
                                  "physics.gravity_mps2.0", "physics.gravity_mps2.1"})
           s += std::string("  ") + axis + ": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
         return s;
       }()),
       "sweep sw.yaml", 2,
       "sw.yaml:1:1: the sweep would plan 10000000000 runs, over max_runs = 100000"},
      {"a million seeds and a grid",
       with(sweep + "grid:\n  entities.ball.mass_kg: [1, 2]\nseeds: 1000000\n"), "sweep sw.yaml", 2,
       "the sweep would plan 2000000 runs, over max_runs = 100000"},
      {"max_runs of zero", with(sweep + "max_runs: 0\n"), "sweep sw.yaml", 2,
       "sw.yaml:3:11: max_runs: must be between 1 and 1000000"},
      {"one path on the grid and random",
       with(sweep + "grid:\n  entities.ball.mass_kg: [1, 2]\nrandom:\n  samples: 2\n  axes:\n    "
                    "entities.ball.mass_kg: {uniform: [1, 2]}\n"),
       "sweep sw.yaml", 2, "this path is also a grid axis"},
      {"zero seeds", with(sweep + "seeds: 0\n"), "sweep sw.yaml", 2,
       "sw.yaml:3:8: seeds: a seed count is between 1 and 1000000"},
      {"seeds as text", with(sweep + "seeds: many\n"), "sweep sw.yaml", 2, "sw.yaml:3:8: seeds:"},
      {"a value listed twice", with(sweep + "grid:\n  entities.ball.mass_kg: [1, 1]\n"),
       "sweep sw.yaml", 2, "are identical"},
      {"--jobs 0", with(sweep), "sweep sw.yaml --jobs 0", 2, "--jobs"},
      {"--shard 3/2", with(sweep), "sweep sw.yaml --shard 3/2", 2,
       "--shard: needs 1 <= I <= N; got '3/2'"},
      {"--shard in words", with(sweep), "sweep sw.yaml --shard two", 2, "--shard: expected I/N"},
      {"--out holding another sweep", with(sweep), "sweep sw.yaml --out other", 2,
       "--out: other holds the sweep 'sx', not 'sw2'; choose another --out",
       [](const std::string& dir) {
         copy_into(templates().sweep_dir, dir + "/other");
         edit_json(dir + "/other/manifest.json", [](nlohmann::json& j) { j["name"] = "sx"; });
         std::ofstream(dir + "/sw.yaml") << "name: sw2\nscenario: s.yaml\n";
         std::ofstream(dir + "/s.yaml") << kBase;
       }},
  };
}

std::vector<BadInput> datasets_rows() {
  const Files robot = {{"s.yaml", kRobot}};
  return {
      {"--frames -1", robot, "dataset s.yaml --out ds --frames -1", 2,
       "--frames: expected a whole number from 1 to 10000000"},
      {"--frames 0", robot, "dataset s.yaml --out ds --frames 0", 2, "--frames"},
      {"--every 0", robot, "dataset s.yaml --out ds --every 0", 2, "--every"},
      {"--split nan", robot, "dataset s.yaml --out ds --split nan,0.5,0.5", 2,
       "--split: expected a number from 0 to 1"},
      {"--split that does not sum to 1", robot, "dataset s.yaml --out ds --split 0.5,0.5,0.5", 2,
       "--split: expected three fractions train,val,test that sum to 1"},
      {"--out that is not empty",
       {{"s.yaml", kRobot}, {"ds/keep", "x"}},
       "dataset s.yaml --out ds",
       2,
       "--out: ds is not empty"},
      {"--out that is a file",
       {{"s.yaml", kRobot}, {"ds", ""}},
       "dataset s.yaml --out ds",
       2,
       "--out: ds is not a directory"},
      {"a scenario without a lidar",
       {{"s.yaml", kBase}},
       "dataset s.yaml --out ds",
       2,
       "--sensor: the scenario has no flash_lidar sensor and no camera or rgbd sensor"},
      {"an unknown --sensor", robot, "dataset s.yaml --out ds --sensor cam", 2,
       "the scenario has no flash_lidar sensor named 'cam'"},
      {"an unknown --format", robot, "dataset s.yaml --out ds --format hdf5", 2, "--format"},
      {"--randomize with a path that is not a key",
       {{"s.yaml", kRobot}, {"r.yaml", "axes:\n  sensors.lidar.fov: {uniform: [5, 40]}\n"}},
       "dataset s.yaml --out ds --randomize r.yaml",
       2,
       "r.yaml:2:22: axes.sensors.lidar.fov: episode 0 draws"},
      {"--randomize draws outside a key's bounds",
       {{"s.yaml", kRobot}, {"r.yaml", "axes:\n  sensors.lidar.fov_deg: {uniform: [5, 500]}\n"}},
       "dataset s.yaml --out ds --randomize r.yaml --frames 20",
       2,
       "r.yaml:2:26: axes.sensors.lidar.fov_deg: episode"},
      {"--randomize without axes",
       {{"s.yaml", kRobot}, {"r.yaml", "axes: {}\n"}},
       "dataset s.yaml --out ds --randomize r.yaml",
       2,
       "r.yaml:1:7: axes: needs at least one axis"},
      {"a missing --randomize file", robot, "dataset s.yaml --out ds --randomize none.yaml", 2,
       "none.yaml: randomisation file not found"},
  };
}

std::vector<BadInput> reports_rows() {
  const auto run_with_summary = [](const std::string& summary) {
    return [summary](const std::string& dir) {
      copy_into(templates().run_dir, dir + "/r");
      fs::remove_all(dir + "/r/report");
      fs::remove(dir + "/r/report.html");
      std::ofstream(dir + "/r/summary.json") << summary;
    };
  };
  const auto sweep_copy = [](const std::string& dir) {
    copy_into(templates().sweep_dir, dir + "/sw");
  };
  return {
      {"a directory that is neither a run nor a sweep",
       {{"d/x", ""}},
       "report d",
       2,
       "is neither a run directory (summary.json) nor a sweep directory"},
      {"summary.json that is a list",
       {},
       "report r",
       2,
       "summary.json: expected a JSON object",
       run_with_summary("[1, 2]")},
      {"summary.json with a text seed",
       {},
       "report r",
       2,
       "summary.json: seed: expected a whole number",
       run_with_summary(R"({"seed": "one"})")},
      {"summary.json with metrics as a list",
       {},
       "report r",
       2,
       "summary.json: metrics: expected a JSON object",
       run_with_summary(R"({"metrics": [1]})")},
      {"summary.json that is not JSON",
       {},
       "report r",
       2,
       "not a finished run directory",
       run_with_summary("{\"outcome\": ")},
      {"an unknown --success column",
       {},
       "report sw --success outcom=captured",
       2,
       "--success: results.csv has no column 'outcom'",
       sweep_copy},
      {"an unknown --metric",
       {},
       "report sw --metric center_error",
       2,
       "--metric: results.csv has no column 'center_error'",
       sweep_copy},
      {"--success without '='",
       {},
       "report sw --success outcome",
       2,
       "--success: expected COLUMN=VALUE",
       sweep_copy},
      {"an unknown --axes path",
       {},
       "report sw --axes entities.ball.mas_kg,seed",
       2,
       "--axes: no sweep axis 'entities.ball.mas_kg'",
       sweep_copy},
      {"--axes without a comma",
       {},
       "report sw --axes entities.ball.mass_kg",
       2,
       "--axes: expected X,Y",
       sweep_copy},
  };
}

std::vector<BadInput> collect_rows() {
  const auto manifest_edit = [](std::function<void(nlohmann::json&)> edit) {
    return [edit](const std::string& dir) {
      copy_into(templates().sweep_dir, dir + "/sw");
      edit_json(dir + "/sw/manifest.json", edit);
    };
  };
  const auto manifest_text = [](const std::string& text) {
    return [text](const std::string& dir) {
      copy_into(templates().sweep_dir, dir + "/sw");
      std::ofstream(dir + "/sw/manifest.json") << text;
    };
  };
  return {
      {"a run index out of range",
       {},
       "collect sw",
       2,
       "manifest.json",
       manifest_edit([](nlohmann::json& j) { j["runs"][1]["index"] = 99; })},
      {"a run id that climbs out",
       {},
       "collect sw",
       2,
       "16 hex digits",
       manifest_edit([](nlohmann::json& j) { j["runs"][0]["id"] = "../../victim"; })},
      {"a sweep name of '..'",
       {},
       "collect sw",
       2,
       "manifest.json",
       manifest_edit([](nlohmann::json& j) { j["name"] = ".."; })},
      {"runs that are text",
       {},
       "collect sw",
       2,
       "manifest.json",
       manifest_edit([](nlohmann::json& j) { j["runs"] = "all"; })},
      {"a manifest that is a list", {}, "collect sw", 2, "manifest.json", manifest_text("[]")},
      {"a manifest that is not JSON", {}, "collect sw", 2, "manifest.json", manifest_text("{")},
      {"a missing shard directory",
       {},
       "collect sw elsewhere",
       2,
       "elsewhere",
       [](const std::string& dir) { copy_into(templates().sweep_dir, dir + "/sw"); }},
      {"a directory that is not a sweep", {{"d/x", ""}}, "collect d", 2, "manifest.json"},
  };
}

TEST(BadInputCatalogue, Yaml) {
  check_rows("yaml", yaml_rows());
}
TEST(BadInputCatalogue, Values) {
  check_rows("values", values_rows());
}
TEST(BadInputCatalogue, Meshes) {
  check_rows("meshes", meshes_rows());
}
TEST(BadInputCatalogue, CommandLine) {
  check_rows("cli", cli_rows());
}
TEST(BadInputCatalogue, Sweeps) {
  check_rows("sweeps", sweeps_rows());
}
TEST(BadInputCatalogue, Datasets) {
  check_rows("datasets", datasets_rows());
}
TEST(BadInputCatalogue, Reports) {
  check_rows("reports", reports_rows());
}
TEST(BadInputCatalogue, Collect) {
  check_rows("collect", collect_rows());
}

TEST(BadInputCatalogue, HoldsAtLeastEightyClassesOverEveryArea) {
  std::size_t total = 0;
  for (const auto& rows : {yaml_rows(), values_rows(), meshes_rows(), cli_rows(), sweeps_rows(),
                           datasets_rows(), reports_rows(), collect_rows()}) {
    EXPECT_GE(rows.size(), 5u);
    total += rows.size();
  }
  EXPECT_GE(total, 80u);
}

}  // namespace bad_input_catalogue_test
}  // namespace vtr
