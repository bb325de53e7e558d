// The COCO writer (engine/dataset/coco_dataset_writer.h): its RLE encoder against hand-counted
// runs and a brute-force decode of random masks; a dataset of hand-drawn object-id images read
// back with nlohmann::json: every box is the tight box of the object's id pixels, every area
// their count, every RLE decodes to exactly them; ids, categories, splits and bytes.
#include "engine/dataset/coco_dataset_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>

#include "engine/dataset/dataset_writer.h"
#include "engine/number_format.h"
#include "tests/engine/dataset/bop_read_back.h"
#include "tests/test_support.h"

namespace vtr {
namespace coco_dataset_writer_test {

namespace fs = std::filesystem;

// COCO's uncompressed RLE expanded the slow way: runs alternate 0, 1, ... from the 0-run, laid
// down each column in turn. Returns a row-major mask, or empty when the counts do not fill it.
std::vector<std::uint8_t> decode_rle(const std::vector<std::uint32_t>& counts, int width,
                                     int height) {
  std::vector<std::uint8_t> column_major;
  std::uint8_t value = 0;
  for (std::uint32_t run : counts) {
    for (std::uint32_t k = 0; k < run; ++k) column_major.push_back(value);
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

TEST(CocoRle, HandCountedRuns) {
  // 2 wide, 3 high: rows [0 1], [1 1], [0 0]; down column 0: 0 1 0, column 1: 1 1 0.
  EXPECT_EQ(coco_rle_counts({0, 1, 1, 1, 0, 0}, 2, 3), (std::vector<std::uint32_t>{1, 1, 1, 2, 1}));
  // A set first pixel starts with an empty 0-run.
  EXPECT_EQ(coco_rle_counts({1, 0, 0, 0}, 2, 2), (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(coco_rle_counts({0, 0, 0, 0, 0, 0}, 3, 2), (std::vector<std::uint32_t>{6}));
  EXPECT_EQ(coco_rle_counts({1, 1, 1, 1, 1, 1}, 3, 2), (std::vector<std::uint32_t>{0, 6}));
  // Row-major input, column-major runs: a row of ones in a 3x3 mask is three runs of one.
  EXPECT_EQ(coco_rle_counts({0, 0, 0, 1, 1, 1, 0, 0, 0}, 3, 3),
            (std::vector<std::uint32_t>{1, 1, 2, 1, 2, 1, 1}));
  EXPECT_THROW(coco_rle_counts({0, 1}, 3, 1), std::invalid_argument);
}

TEST(CocoRle, RandomMasksDecodeBack) {
  std::mt19937 rng(20);
  for (int trial = 0; trial < 200; ++trial) {
    const int width = 1 + static_cast<int>(rng() % 17), height = 1 + static_cast<int>(rng() % 13);
    const double p = (rng() % 100) / 100.0;
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) * height);
    for (auto& m : mask) m = (rng() % 1000) < p * 1000 ? 1 : 0;
    const std::vector<std::uint32_t> counts = coco_rle_counts(mask, width, height);
    ASSERT_EQ(decode_rle(counts, width, height), mask) << trial;
    for (std::size_t i = 1; i < counts.size(); ++i) EXPECT_GT(counts[i], 0u) << trial;
  }
}

TEST(CocoMaskBox, TightBoxInPixelEdges) {
  std::vector<std::uint8_t> mask(6 * 4, 0);
  mask[1 * 6 + 2] = mask[3 * 6 + 4] = 1;  // (row 1, col 2) and (row 3, col 4)
  EXPECT_EQ(coco_mask_box(mask, 6, 4), (std::array<int, 4>{2, 1, 3, 3}));
  EXPECT_FALSE(coco_mask_box(std::vector<std::uint8_t>(24, 0), 6, 4));
}

constexpr int kWidth = 40, kHeight = 30;

// A sample whose object ids are drawn by hand: id 1 a rectangle, ids 2 and 3 (one object of two
// bodies) an L and a separate blob, id 4 labelled but hidden; the left image an RGB ramp.
DatasetSample sample(std::uint64_t index, int shift) {
  DatasetSample s;
  s.index = index;
  s.episode = index / 2;
  s.frame = 3 * index;
  s.stamp_s = 0.1 * index;
  s.sensor = "cam";
  s.sensor_type = "camera";
  DatasetImage left;
  left.name = "left";
  left.rows = kHeight;
  left.cols = kWidth;
  left.channels = 3;
  for (int i = 0; i < kWidth * kHeight * 3; ++i) left.u8.push_back(static_cast<std::uint8_t>(i));
  s.images.push_back(left);
  std::vector<std::uint32_t> ids(kWidth * kHeight, 0);
  const auto put = [&](int row, int col, std::uint32_t id) {
    ids[static_cast<std::size_t>(row) * kWidth + col] = id;
  };
  for (int r = 3; r < 9; ++r)
    for (int c = 5 + shift; c < 17 + shift; ++c) put(r, c, 1);
  for (int r = 12; r < 25; ++r) put(r, 20, 2);  // the L's upright
  for (int c = 20; c < 31; ++c) put(24, c, 2);  // its foot
  for (int r = 27; r < 30; ++r)
    for (int c = 36; c < 40; ++c) put(r, c, 3);  // a blob at the corner, same object
  s.channels.push_back({"object_id", "id", kHeight, kWidth, {}, ids});
  s.channels.push_back({"depth", "m", kHeight, kWidth, std::vector<float>(ids.size(), 5.0f), {}});
  ObjectLabel a, b, hidden;
  a.name = "crate", a.category = "shape", a.ids = {1};
  b.name = "receiver", b.category = "pseudo_receiver", b.ids = {2, 3};
  hidden.name = "post", hidden.category = "shape", hidden.ids = {4};
  s.objects = {a, b, hidden};
  return s;
}

std::vector<std::uint8_t> mask_of(const DatasetSample& s, const std::vector<std::uint32_t>& ids) {
  const DatasetChannel* c = s.channel("object_id");
  std::vector<std::uint8_t> mask(c->u32.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = std::find(ids.begin(), ids.end(), c->u32[i]) != ids.end();
  return mask;
}

std::string write_dataset(const std::string& dir, const std::vector<std::string>& splits) {
  fs::create_directories(dir);
  const std::unique_ptr<DatasetWriter> w = make_dataset_writer("coco");
  DatasetInfo info;
  info.dir = dir;
  info.scenario = "hand_drawn";
  info.seed = 7;
  info.sensor = {{"sensor", "cam"}, {"type", "camera"}};
  w->begin(info);
  for (std::uint64_t i = 0; i < splits.size(); ++i) w->write(sample(i, static_cast<int>(i)));
  w->assign_splits(splits);
  w->finish();
  return w->card_section();
}

TEST(CocoDatasetWriter, AnnotationsAgreeWithTheObjectIdMasks) {
  const std::string dir = test::make_temp_dir("coco-writer") + "/d";
  const std::string card = write_dataset(dir, {"train", "train", "val"});
  EXPECT_TRUE(fs::exists(dir + "/annotations/instances_train.json"));
  EXPECT_TRUE(fs::exists(dir + "/annotations/instances_val.json"));
  EXPECT_FALSE(fs::exists(dir + "/annotations/instances_test.json")) << "no image in test";
  EXPECT_NE(card.find("| 1 | `crate` | shape |"), std::string::npos) << card;
  EXPECT_NE(card.find("| 2 | `receiver` | pseudo_receiver |"), std::string::npos);
  EXPECT_NE(card.find("| 3 | `post` | shape |"), std::string::npos);

  std::set<std::uint64_t> annotation_ids;
  int annotations = 0;
  for (const auto& [split, image_ids] :
       std::vector<std::pair<std::string, std::vector<std::uint64_t>>>{{"train", {0, 1}},
                                                                       {"val", {2}}}) {
    const nlohmann::json coco =
        bop_test::read_json(dir + "/annotations/instances_" + split + ".json");
    for (const char* key : {"info", "licenses", "images", "annotations", "categories"})
      EXPECT_TRUE(coco.contains(key)) << key;
    ASSERT_EQ(coco["categories"].size(), 3u);
    EXPECT_EQ(coco["categories"][1]["id"], 2);
    EXPECT_EQ(coco["categories"][1]["name"], "receiver");
    EXPECT_EQ(coco["categories"][1]["supercategory"], "pseudo_receiver");
    ASSERT_EQ(coco["images"].size(), image_ids.size());
    for (std::size_t k = 0; k < image_ids.size(); ++k) {
      const nlohmann::json& im = coco["images"][k];
      EXPECT_EQ(im["id"], image_ids[k]);
      EXPECT_EQ(im["width"], kWidth);
      EXPECT_EQ(im["height"], kHeight);
      const std::string file = im["file_name"].get<std::string>();
      EXPECT_EQ(file, sequence_stem(image_ids[k]) + ".png");
      const bop_test::Png png = bop_test::load_png(dir + "/images/" + file);
      EXPECT_EQ(png.width, kWidth);
      EXPECT_EQ(png.channels, 3);
      EXPECT_EQ(png.v[5], 5) << "the left image's bytes";
    }
    // Two visible objects per image (the hidden post gets no annotation).
    ASSERT_EQ(coco["annotations"].size(), 2 * image_ids.size());
    for (const nlohmann::json& a : coco["annotations"]) {
      ++annotations;
      EXPECT_TRUE(annotation_ids.insert(a["id"].get<std::uint64_t>()).second) << "unique ids";
      const std::uint64_t image = a["image_id"].get<std::uint64_t>();
      const int category = a["category_id"].get<int>();
      ASSERT_TRUE(category == 1 || category == 2);
      const DatasetSample s = sample(image, static_cast<int>(image));
      const std::vector<std::uint8_t> truth = mask_of(
          s, category == 1 ? std::vector<std::uint32_t>{1} : std::vector<std::uint32_t>{2, 3});
      EXPECT_EQ(a["iscrowd"], 0);
      EXPECT_EQ(a["segmentation"]["size"], nlohmann::json({kHeight, kWidth}));
      EXPECT_EQ(decode_rle(a["segmentation"]["counts"].get<std::vector<std::uint32_t>>(), kWidth,
                           kHeight),
                truth);
      const double count = static_cast<double>(std::count(truth.begin(), truth.end(), 1));
      EXPECT_EQ(a["area"].get<double>(), count);
      // Hand-drawn boxes: the rectangle 12 x 6 at (5 + shift, 3); the receiver's L and blob
      // from column 20 to 39, row 12 to 29.
      const std::vector<double> box = a["bbox"].get<std::vector<double>>();
      if (category == 1) {
        EXPECT_EQ(box, (std::vector<double>{5.0 + image, 3, 12, 6}));
        EXPECT_EQ(count, 72);
      } else {
        EXPECT_EQ(box, (std::vector<double>{20, 12, 20, 18}));
        EXPECT_EQ(count, 13 + 10 + 12);
      }
    }
  }
  EXPECT_EQ(annotations, 6);
  EXPECT_EQ(*annotation_ids.begin(), 1u);
  EXPECT_EQ(*annotation_ids.rbegin(), 6u);

  // Same samples, same bytes.
  const std::string again = test::make_temp_dir("coco-writer") + "/d";
  write_dataset(again, {"train", "train", "val"});
  for (const char* file : {"/annotations/instances_train.json", "/annotations/instances_val.json",
                           "/images/000002.png"})
    EXPECT_EQ(test::read_file(dir + file), test::read_file(again + file)) << file;
}

TEST(CocoDatasetWriter, RefusesOtherSensorsAndSamplesWithoutIds) {
  const std::unique_ptr<DatasetWriter> w = make_dataset_writer("coco");
  EXPECT_EQ(w->format(), "coco");
  const std::vector<std::string> formats = dataset_formats();
  for (const char* f : {"native", "bop", "coco", "yolo"})
    EXPECT_NE(std::find(formats.begin(), formats.end(), f), formats.end()) << f;
  EXPECT_EQ(make_dataset_writer("yolo")->format(), "yolo");
  const std::string why = w->unsupported_sensor({{"sensor", "lidar"}, {"type", "flash_lidar"}});
  EXPECT_NE(why.find("format coco stores camera images; sensor 'lidar' is a flash_lidar"),
            std::string::npos)
      << why;
  EXPECT_EQ(w->unsupported_sensor({{"sensor", "cam"}, {"type", "camera"}}), "");
  EXPECT_EQ(w->unsupported_sensor({{"sensor", "d435"}, {"type", "rgbd"}}), "");
  const std::string dir = test::make_temp_dir("coco-writer") + "/bad";
  fs::create_directories(dir);
  DatasetInfo info;
  info.dir = dir;
  w->begin(info);
  DatasetSample s = sample(0, 0);
  s.channels.clear();
  EXPECT_THROW(w->write(s), std::invalid_argument);
  s = sample(0, 0);
  s.channels[0].u32.pop_back();
  EXPECT_THROW(w->write(s), std::invalid_argument);
}

TEST(CocoDatasetWriter, InfraredImagesStaySixteenBit) {
  const std::string dir = test::make_temp_dir("coco-writer") + "/ir";
  fs::create_directories(dir);
  const std::unique_ptr<DatasetWriter> w = make_dataset_writer("coco");
  DatasetInfo info;
  info.dir = dir;
  w->begin(info);
  DatasetSample s = sample(0, 0);
  s.images[0].channels = 1;
  s.images[0].bit_depth = 16;
  s.images[0].u8.clear();
  s.images[0].u16.assign(kWidth * kHeight, 40000);
  w->write(s);
  w->finish();
  const bop_test::Png png = bop_test::load_png(dir + "/images/000000.png");
  EXPECT_EQ(png.bit_depth, 16);
  EXPECT_EQ(png.channels, 1);
  EXPECT_EQ(png.at(3, 7), 40000);
  EXPECT_EQ(bop_test::read_json(dir + "/annotations/instances_train.json")["annotations"].size(),
            2u);
}

TEST(DetectionSampleIndex, CocoAndYoloRecordTheRandomisedValuesInSamplesCsv) {
  // The dataset card says the randomised values are in samples.csv: both detection formats
  // write it, one row per sample with one column per randomised axis (augment.KEY included).
  for (const char* format : {"coco", "yolo"}) {
    const std::string dir = test::make_temp_dir(std::string("detection-index-") + format) + "/d";
    fs::create_directories(dir);
    const std::unique_ptr<DatasetWriter> w = make_dataset_writer(format);
    DatasetInfo info;
    info.dir = dir;
    info.scenario = "hand_drawn";
    info.seed = 7;
    info.sensor = {{"sensor", "cam"}, {"type", "camera"}};
    info.randomised_axes = {"sensors.cam.exposure_s", "augment.brightness"};
    w->begin(info);
    for (std::uint64_t i = 0; i < 2; ++i) {
      DatasetSample s = sample(i, static_cast<int>(i));
      s.seed = 7 + s.episode;
      s.randomised = {{"augment.brightness", i == 0 ? "0.9" : "1.1"},
                      {"sensors.cam.exposure_s", "0.0002"}};
      w->write(s);
    }
    w->assign_splits({"train", "val"});
    w->finish();
    EXPECT_EQ(test::read_file(dir + "/samples.csv"),
              "sample,episode,seed,frame,t_s,sensors.cam.exposure_s,augment.brightness\n"
              "0,0,7,0,0,0.0002,0.9\n"
              "1,0,7,3,0.1,0.0002,1.1\n")
        << format;
    EXPECT_FALSE(fs::exists(dir + "/samples.csv.partial")) << format;
    EXPECT_NE(w->card_section().find("| `samples.csv` |"), std::string::npos) << format;
  }
}

}  // namespace coco_dataset_writer_test
}  // namespace vtr
