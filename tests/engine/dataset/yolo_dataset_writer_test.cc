// The YOLO writer (engine/dataset/yolo_dataset_writer.h): label lines against hand-normalised
// boxes of hand-drawn object-id images, Ultralytics' layout (images/ and labels/ per split,
// data.yaml), hidden objects without lines, same samples -> same bytes, other sensors refused.
#include "engine/dataset/yolo_dataset_writer.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "engine/dataset/dataset_writer.h"
#include "engine/number_format.h"
#include "tests/test_support.h"

namespace vtr {
namespace yolo_dataset_writer_test {

namespace fs = std::filesystem;

constexpr int kWidth = 80, kHeight = 60;

// Object 1 a 10 x 5 rectangle at (10 + index, 5), object 2 (ids 2 and 3) two blobs spanning
// columns 40..79 and rows 30..59, object 3 hidden; a grey image.
DatasetSample sample(std::uint64_t index) {
  DatasetSample s;
  s.index = index;
  s.sensor_type = "camera";
  DatasetImage left;
  left.name = "left";
  left.rows = kHeight;
  left.cols = kWidth;
  left.channels = 1;
  left.u8.assign(kWidth * kHeight, static_cast<std::uint8_t>(40 + index));
  s.images.push_back(left);
  std::vector<std::uint32_t> ids(kWidth * kHeight, 0);
  for (int r = 5; r < 10; ++r)
    for (int c = 10 + static_cast<int>(index); c < 20 + static_cast<int>(index); ++c)
      ids[static_cast<std::size_t>(r) * kWidth + c] = 1;
  ids[30 * kWidth + 40] = 2;
  ids[59 * kWidth + 79] = 3;
  s.channels.push_back({"object_id", "id", kHeight, kWidth, {}, ids});
  ObjectLabel a, b, hidden;
  a.name = "crate", a.category = "shape", a.ids = {1};
  b.name = "receiver", b.category = "pseudo_receiver", b.ids = {2, 3};
  hidden.name = "post", hidden.category = "shape", hidden.ids = {4};
  s.objects = {a, hidden, b};
  return s;
}

void write_dataset(const std::string& dir, const std::vector<std::string>& splits) {
  fs::create_directories(dir);
  const std::unique_ptr<DatasetWriter> w = make_dataset_writer("yolo");
  DatasetInfo info;
  info.dir = dir;
  w->begin(info);
  for (std::uint64_t i = 0; i < splits.size(); ++i) w->write(sample(i));
  EXPECT_TRUE(fs::exists(dir + "/staging/000000.png")) << "staged until the splits are known";
  w->assign_splits(splits);
  w->finish();
}

TEST(YoloLabelLine, NormalisedCentreAndSize) {
  // Columns 10..19, rows 5..9 of 80 x 60: centre (15, 7.5) px, size 10 x 5 px.
  EXPECT_EQ(yolo_label_line(2, {10, 5, 10, 5}, 80, 60), "2 0.187500 0.125000 0.125000 0.083333\n");
  // The whole image.
  EXPECT_EQ(yolo_label_line(0, {0, 0, 80, 60}, 80, 60), "0 0.500000 0.500000 1.000000 1.000000\n");
}

TEST(YoloDatasetWriter, UltralyticsLayoutAndLines) {
  const std::string dir = test::make_temp_dir("yolo-writer") + "/d";
  write_dataset(dir, {"train", "val", "test"});
  EXPECT_FALSE(fs::exists(dir + "/staging"));
  const std::vector<std::string> splits = {"train", "val", "test"};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string stem = sequence_stem(i);
    ASSERT_TRUE(fs::exists(dir + "/images/" + splits[i] + "/" + stem + ".png")) << i;
    const std::string labels = test::read_file(dir + "/labels/" + splits[i] + "/" + stem + ".txt");
    // class 0 = crate (first labelled), 1 = post (hidden: no line), 2 = receiver.
    char crate[64];
    std::snprintf(crate, sizeof crate, "0 %.6f 0.125000 0.125000 0.083333\n", (15.0 + i) / 80);
    EXPECT_EQ(labels, std::string(crate) + "2 0.750000 0.750000 0.500000 0.500000\n") << i;
  }
  const YAML::Node data = YAML::LoadFile(dir + "/data.yaml");
  EXPECT_EQ(fs::path(data["path"].as<std::string>()), fs::absolute(dir).lexically_normal());
  EXPECT_EQ(data["train"].as<std::string>(), "images/train");
  EXPECT_EQ(data["val"].as<std::string>(), "images/val");
  EXPECT_EQ(data["test"].as<std::string>(), "images/test");
  ASSERT_EQ(data["names"].size(), 3u);
  EXPECT_EQ(data["names"][0].as<std::string>(), "crate");
  EXPECT_EQ(data["names"][1].as<std::string>(), "post");
  EXPECT_EQ(data["names"][2].as<std::string>(), "receiver");

  const std::string again = test::make_temp_dir("yolo-writer") + "/d";
  write_dataset(again, {"train", "val", "test"});
  for (const char* file : {"/labels/val/000001.txt", "/images/test/000002.png"})
    EXPECT_EQ(test::read_file(dir + file), test::read_file(again + file)) << file;
}

TEST(YoloDatasetWriter, EmptySplitsStillExistAndOtherSensorsAreRefused) {
  const std::string dir = test::make_temp_dir("yolo-writer") + "/d";
  write_dataset(dir, {"train"});
  EXPECT_TRUE(fs::is_directory(dir + "/images/val"));
  EXPECT_TRUE(fs::is_directory(dir + "/labels/test"));
  const std::unique_ptr<DatasetWriter> w = make_dataset_writer("yolo");
  const std::string why = w->unsupported_sensor({{"sensor", "lidar"}, {"type", "flash_lidar"}});
  EXPECT_NE(why.find("format yolo stores camera images; sensor 'lidar' is a flash_lidar"),
            std::string::npos)
      << why;
  EXPECT_EQ(w->unsupported_sensor({{"sensor", "d435"}, {"type", "rgbd"}}), "");
  DatasetSample s = sample(0);
  s.images.clear();
  EXPECT_THROW(w->write(s), std::invalid_argument);
}

}  // namespace yolo_dataset_writer_test
}  // namespace vtr
