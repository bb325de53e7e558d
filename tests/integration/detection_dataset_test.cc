// `vtr dataset --format coco` and `--format yolo` on a small camera scene (160x120: the pseudo
// receiver partly behind a post, a crate cut by the image edge), read back: every COCO box is
// the tight box of the object's pixels in the object-id image that `--format native` writes for
// the same seed, every area their count, every RLE decodes to exactly them, categories and ids
// are consistent, the YOLO lines are the same boxes normalised; and the shipped camera
// randomisation file on the shipped EO stereo scenario: same seed, same bytes, the augmentation
// changes the images but not the labels.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tests/engine/dataset/bop_read_back.h"
#include "tests/test_support.h"

namespace vtr {
namespace detection_dataset_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;

const char* kScene = R"(name: detection_camera
seed: 5
duration_s: 1
physics: {dt_s: 0.01}
environment:
  lighting: {sun_azimuth_deg: 200, sun_elevation_deg: 40, sun_irradiance_wpm2: 1000,
             ambient_fraction: 0.25}
materials:
  asphalt: {color_rgb: [0.12, 0.12, 0.12], temperature_k: 300}
  wagon: {color_rgb: [0.5, 0.1, 0.08], temperature_k: 295, emissivity: 0.9}
  pattern: {color_rgb: [0.85, 0.85, 0.85], temperature_k: 293, emissivity: 0.92,
            pattern: {type: random_shapes, feature_size_m: 0.05, seed: 3}}
entities:
  - name: lot
    shape: {plane: {}}
    material: asphalt
  - name: rig
    shape: {box: {size_m: [0.2, 0.2, 0.2]}}
    pose: {xyz_m: [0, 0, 1.2]}
  - name: receiver
    model: pseudo_receiver
    pose: {xyz_m: [6.0, 0.3, 1.5], rpy_deg: [0, 0, 150]}
    params: {pattern_material: pattern, frame_material: wagon, approach_distance_m: 2,
             approach_speed_mps: 1, start_delay_s: 0}
  - name: post
    shape: {cylinder: {radius_m: 0.12, length_m: 1.0}}
    pose: {xyz_m: [4.0, 0.15, 1.3]}
    material: wagon
  - name: crate
    shape: {box: {size_m: [0.5, 0.5, 0.5]}}
    pose: {xyz_m: [5.0, 2.6, 1.0], rpy_deg: [0, 0, 20]}
    material: pattern
sensors:
  - name: cam
    type: camera
    mount: {entity: rig, xyz_m: [0.1, 0, 0.2], rpy_deg: [0, 3, 0]}
    resolution: [160, 120]
    fov_deg: 56
    rate_hz: 10
)";

std::string stem(std::uint64_t id) {
  char s[16];
  std::snprintf(s, sizeof s, "%06llu", static_cast<unsigned long long>(id));
  return s;
}

// Reads a (rows, cols) '<u4' .npy written by vtr.
std::vector<std::uint32_t> read_npy_u32(const std::string& path, int* rows, int* cols) {
  const std::string bytes = test::read_file(path);
  const std::size_t header_length =
      static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
  const std::string header = bytes.substr(10, header_length);
  EXPECT_NE(header.find("'descr': '<u4'"), std::string::npos) << header;
  EXPECT_EQ(std::sscanf(header.c_str() + header.find("'shape': (") + 10, "%d, %d", rows, cols), 2);
  std::vector<std::uint32_t> values(static_cast<std::size_t>(*rows) * *cols);
  EXPECT_EQ(bytes.size(), 10 + header_length + values.size() * 4);
  std::memcpy(values.data(), bytes.data() + 10 + header_length, values.size() * 4);
  return values;
}

// COCO's uncompressed RLE expanded the slow way (column-major runs from the 0-run), row-major.
std::vector<std::uint8_t> decode_rle(const std::vector<std::uint32_t>& counts, int width,
                                     int height) {
  std::vector<std::uint8_t> column_major;
  std::uint8_t value = 0;
  for (std::uint32_t run : counts) {
    column_major.insert(column_major.end(), run, value);
    value = 1 - value;
  }
  if (column_major.size() != static_cast<std::size_t>(width) * height) return {};
  std::vector<std::uint8_t> mask(column_major.size());
  for (int col = 0; col < width; ++col)
    for (int row = 0; row < height; ++row)
      mask[static_cast<std::size_t>(row) * width + col] =
          column_major[static_cast<std::size_t>(col) * height + row];
  return mask;
}

struct Truth {
  std::vector<std::uint8_t> mask;
  std::size_t count = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

// Each labelled object's mask in sample `s` of the native dataset `dir`, by entity name.
std::map<std::string, Truth> native_truth(const std::string& dir, std::uint64_t s, int* width,
                                          int* height) {
  const std::vector<std::uint32_t> ids =
      read_npy_u32(dir + "/samples/" + stem(s) + "_object_id.npy", height, width);
  const nlohmann::json labels = bop_test::read_json(dir + "/samples/" + stem(s) + "_labels.json");
  std::map<std::string, Truth> out;
  for (const nlohmann::json& o : labels["objects"]) {
    Truth t;
    const std::vector<std::uint32_t> own = o["object_ids"].get<std::vector<std::uint32_t>>();
    t.mask.assign(ids.size(), 0);
    for (int r = 0; r < *height; ++r)
      for (int c = 0; c < *width; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * *width + c;
        if (std::find(own.begin(), own.end(), ids[i]) == own.end()) continue;
        t.mask[i] = 1;
        ++t.count;
        t.x0 = std::min(t.x0, c), t.y0 = std::min(t.y0, r), t.x1 = std::max(t.x1, c),
        t.y1 = std::max(t.y1, r);
      }
    EXPECT_EQ(o["pixel_count"].get<std::size_t>(), t.count) << o["name"];
    out[o["name"].get<std::string>()] = t;
  }
  return out;
}

std::string make_scene() {
  const std::string dir = test::make_temp_dir("detection-scene");
  std::ofstream(dir + "/detection_camera.yaml") << kScene;
  return dir + "/detection_camera.yaml";
}

TEST(DetectionDataset, CocoAndYoloBoxesAreTheObjectIdMasks) {
  const std::string scenario = make_scene();
  const std::string root = test::make_temp_dir("detection-dataset");
  const std::string args = " --frames 3 --every 3 --split 0.67,0,0.33 2>/dev/null";
  for (const char* format : {"native", "coco", "yolo"})
    ASSERT_EQ(test::run_shell(kVtr + " dataset " + scenario + " --out " + root + "/" + format +
                              " --format " + format + args),
              0)
        << format;
  const std::string native = root + "/native", coco = root + "/coco", yolo = root + "/yolo";
  const std::vector<std::string> split = {"train", "train", "test"};
  EXPECT_FALSE(fs::exists(coco + "/annotations/instances_val.json")) << "val holds no sample";
  EXPECT_NE(test::read_file(coco + "/README.md").find("## Files (format `coco`)"),
            std::string::npos);
  EXPECT_NE(test::read_file(yolo + "/README.md").find("## Files (format `yolo`)"),
            std::string::npos);

  std::map<std::string, nlohmann::json> instances;
  for (const char* s : {"train", "test"})
    instances[s] = bop_test::read_json(coco + "/annotations/instances_" + s + ".json");
  const nlohmann::json& categories = instances["train"]["categories"];
  ASSERT_EQ(categories.size(), 3u);
  EXPECT_EQ(categories, instances["test"]["categories"]);
  std::map<int, std::string> name_of;
  for (const nlohmann::json& c : categories) name_of[c["id"].get<int>()] = c["name"];
  EXPECT_EQ(name_of[1], "receiver");
  EXPECT_EQ(categories[0]["supercategory"], "pseudo_receiver");
  EXPECT_EQ(name_of[2], "post");
  EXPECT_EQ(name_of[3], "crate");
  const YAML::Node data = YAML::LoadFile(yolo + "/data.yaml");
  for (int k = 0; k < 3; ++k) EXPECT_EQ(data["names"][k].as<std::string>(), name_of[k + 1]);

  std::set<std::uint64_t> annotation_ids;
  int boxes = 0;
  double worst_yolo = 0;
  for (std::uint64_t s = 0; s < 3; ++s) {
    SCOPED_TRACE("sample " + std::to_string(s));
    int width = 0, height = 0;
    const std::map<std::string, Truth> truth = native_truth(native, s, &width, &height);
    ASSERT_EQ(width, 160);
    ASSERT_EQ(truth.size(), 3u);
    const nlohmann::json& file = instances[split[s]];
    const auto image = std::find_if(file["images"].begin(), file["images"].end(),
                                    [&](const nlohmann::json& im) { return im["id"] == s; });
    ASSERT_NE(image, file["images"].end());
    EXPECT_EQ((*image)["width"], 160);
    EXPECT_EQ((*image)["height"], 120);
    // The same image bytes as the native format's, in both formats.
    const std::string left = test::read_file(native + "/samples/" + stem(s) + "_left.png");
    EXPECT_EQ(test::read_file(coco + "/images/" + (*image)["file_name"].get<std::string>()), left);
    EXPECT_EQ(test::read_file(yolo + "/images/" + split[s] + "/" + stem(s) + ".png"), left);

    std::set<std::string> annotated;
    for (const nlohmann::json& a : file["annotations"]) {
      if (a["image_id"] != s) continue;
      EXPECT_TRUE(annotation_ids.insert(a["id"].get<std::uint64_t>()).second);
      const std::string name = name_of.at(a["category_id"].get<int>());
      SCOPED_TRACE(name);
      EXPECT_TRUE(annotated.insert(name).second) << "one annotation per object";
      const Truth& t = truth.at(name);
      ASSERT_GT(t.count, 0u) << "no annotation for a hidden object";
      EXPECT_EQ(a["bbox"].get<std::vector<double>>(),
                (std::vector<double>{static_cast<double>(t.x0), static_cast<double>(t.y0),
                                     static_cast<double>(t.x1 - t.x0 + 1),
                                     static_cast<double>(t.y1 - t.y0 + 1)}));
      EXPECT_EQ(a["area"].get<double>(), static_cast<double>(t.count));
      EXPECT_EQ(a["iscrowd"], 0);
      EXPECT_EQ(a["segmentation"]["size"], nlohmann::json({120, 160}));
      EXPECT_EQ(decode_rle(a["segmentation"]["counts"].get<std::vector<std::uint32_t>>(), 160, 120),
                t.mask);
      ++boxes;
    }
    for (const auto& [name, t] : truth) EXPECT_EQ(annotated.count(name), t.count > 0 ? 1u : 0u);

    // YOLO: one line per visible object, the same box over the image size.
    std::istringstream lines(
        test::read_file(yolo + "/labels/" + split[s] + "/" + stem(s) + ".txt"));
    std::size_t cls = 0;
    double cx = 0, cy = 0, w = 0, h = 0;
    std::size_t yolo_lines = 0;
    while (lines >> cls >> cx >> cy >> w >> h) {
      ++yolo_lines;
      const Truth& t = truth.at(name_of.at(static_cast<int>(cls) + 1));
      const double err = std::max({std::abs(cx - (t.x0 + t.x1 + 1) / 2.0 / 160),
                                   std::abs(cy - (t.y0 + t.y1 + 1) / 2.0 / 120),
                                   std::abs(w - (t.x1 - t.x0 + 1) / 160.0),
                                   std::abs(h - (t.y1 - t.y0 + 1) / 120.0)});
      worst_yolo = std::max(worst_yolo, err);
    }
    EXPECT_EQ(yolo_lines, annotated.size());
  }
  EXPECT_GE(boxes, 6) << "the receiver and the crate at least in every frame";
  EXPECT_LE(worst_yolo, 5e-7) << "6 decimals";
  std::printf(
      "[ figures  ] %d COCO boxes checked against the object-id masks; worst YOLO "
      "coordinate error %.2g\n",
      boxes, worst_yolo);
}

TEST(DetectionDataset, ShippedCameraRandomisationIsReproducibleAndAugmentsOnlyTheImages) {
  const std::string root = test::make_temp_dir("detection-random");
  const std::string randomize =
      std::string(VTR_SOURCE_DIR) + "/scenarios/datasets/camera_domain_randomization.yaml";
  // The same axes without `augment:`: the physical randomisation alone.
  const YAML::Node full = YAML::LoadFile(randomize);
  YAML::Node axes_only;
  axes_only["axes"] = full["axes"];
  std::ofstream(root + "/axes_only.yaml") << axes_only;
  const std::string base = kVtr + " dataset " + std::string(VTR_SOURCE_DIR) +
                           "/scenarios/stereo_pseudo_receiver_eo.yaml --frames 2 --seed 4 "
                           "--set sensors.eo.resolution=[160,120] --set pipelines=[] ";
  for (const auto& [name, rest] : std::vector<std::pair<std::string, std::string>>{
           {"coco", "--format coco --randomize " + randomize},
           {"again", "--format coco --randomize " + randomize},
           {"native", "--format native --randomize " + randomize},
           {"plain", "--format native --randomize " + root + "/axes_only.yaml"}})
    ASSERT_EQ(test::run_shell(base + rest + " --out " + root + "/" + name + " 2>/dev/null"), 0)
        << name;
  const std::string coco = root + "/coco";
  EXPECT_EQ(test::read_file(coco + "/annotations/instances_train.json"),
            test::read_file(root + "/again/annotations/instances_train.json"));
  for (int s = 0; s < 2; ++s) {
    SCOPED_TRACE("sample " + std::to_string(s));
    const std::string png = "/images/" + stem(s) + ".png";
    EXPECT_EQ(test::read_file(coco + png), test::read_file(root + "/again" + png));
    const std::string left = "/samples/" + stem(s) + "_left.png";
    EXPECT_EQ(test::read_file(coco + png), test::read_file(root + "/native" + left));
    EXPECT_NE(test::read_file(root + "/native" + left), test::read_file(root + "/plain" + left))
        << "the augmentation changes the image";
    const std::string ids = "/samples/" + stem(s) + "_object_id.npy";
    EXPECT_EQ(test::read_file(root + "/native" + ids), test::read_file(root + "/plain" + ids))
        << "and not the truth";
    const nlohmann::json labels =
        bop_test::read_json(root + "/native/samples/" + stem(s) + "_labels.json");
    for (const char* key : {"augment.motion_blur_px", "augment.hue_deg",
                            "environment.lighting.sun_elevation_deg", "sensors.eo.exposure_s"})
      EXPECT_TRUE(labels["randomised"].contains(key)) << key;
    const double blur = labels["randomised"]["augment.motion_blur_px"].get<double>();
    EXPECT_GE(blur, 0.0);
    EXPECT_LT(blur, 6.0);
  }
  const std::string card = test::read_file(coco + "/README.md");
  for (const char* needle : {"## Image augmentation", "| `motion_blur_px` | uniform [0, 6) |",
                             "`sensors.eo.exposure_s`"})
    EXPECT_NE(card.find(needle), std::string::npos) << needle;
  EXPECT_NE(test::read_file(root + "/native/samples.csv").find("augment.brightness"),
            std::string::npos);
  // A LiDAR cannot be augmented: exit code 2, naming the key.
  std::string out;
  EXPECT_EQ(test::run_shell(kVtr + " dataset ground_test_fov30 --frames 1 --randomize " +
                                randomize + " --out " + root + "/lidar 2>&1",
                            &out),
            2)
      << out;
  EXPECT_NE(out.find("augment"), std::string::npos) << out;
}

TEST(DetectionDataset, SigintBetweenEpisodesStillCompletesTheDataset) {
  // SIGINT once the first sample is stored: it lands while a later episode loads or runs, and
  // either way the dataset ends as documented (exit 130, the card, splits and annotations
  // written, no .partial file), never "nothing was written" over a half-written directory.
  const std::string root = test::make_temp_dir("detection-sigint");
  std::ofstream(root + "/scene.yaml") << kScene;
  std::ofstream(root + "/r.yaml") << "axes:\n  entities.post.pose.xyz_m.0: {uniform: [3.5, 4.5]}\n";
  const std::string d = root + "/d";
  const std::string script = "cd '" + root + "' && (" + kVtr +
                             " dataset scene.yaml --out d --frames 200 --format coco --randomize "
                             "r.yaml 2>err & pid=$!; for i in $(seq 1 1200); do [ -e "
                             "d/images/000000.png ] && break; sleep 0.05; done; kill -INT $pid; "
                             "wait $pid; echo $? > rc)";
  ASSERT_EQ(test::run_shell(script), 0);
  EXPECT_EQ(test::read_file(root + "/rc"), "130\n") << test::read_file(root + "/err");
  for (const char* file : {"/README.md", "/splits.csv", "/samples.csv", "/objects.json",
                           "/annotations/instances_train.json"})
    EXPECT_TRUE(fs::exists(d + file)) << file << "\n" << test::read_file(root + "/err");
  for (const auto& entry : fs::directory_iterator(d))
    EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
  EXPECT_EQ(test::read_file(root + "/err").find("nothing was written"), std::string::npos);
}

}  // namespace detection_dataset_test
}  // namespace vtr
