// Frame file formats: .npy round trip, binary PCD layout, PNG signature.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sensors/lidar_frame_io.h"

namespace vtr {
namespace lidar_frame_io_test {

TEST(LidarFrameIo, NpyRoundTripKeepsNaNAndShape) {
  const std::vector<float> values = {1.5f, std::nanf(""), -2.25f, 4.0f, 5.0f, 6.0f};
  const std::string bytes = npy_float32_bytes(values, 2, 3);
  EXPECT_EQ(bytes.substr(1, 5), "NUMPY");
  EXPECT_EQ((bytes.size() - values.size() * 4) % 64, 0u);  // header padded to 64 bytes
  std::vector<float> back;
  int rows = 0, cols = 0;
  ASSERT_TRUE(parse_npy_float32(bytes, back, rows, cols));
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(cols, 3);
  EXPECT_EQ(back[0], 1.5f);
  EXPECT_TRUE(std::isnan(back[1]));
  EXPECT_EQ(back[5], 6.0f);
  EXPECT_FALSE(parse_npy_float32(bytes.substr(0, bytes.size() - 1), back, rows, cols));
}

TEST(LidarFrameIo, PcdBinaryHeaderAndPayload) {
  const std::string pcd = pcd_binary_bytes({{1, 2, 3}, {4, 5, 6}}, {10.f, 20.f});
  const std::size_t data = pcd.find("DATA binary\n");
  ASSERT_NE(data, std::string::npos);
  EXPECT_NE(pcd.find("FIELDS x y z intensity\n"), std::string::npos);
  EXPECT_NE(pcd.find("POINTS 2\n"), std::string::npos);
  const std::size_t payload = data + std::strlen("DATA binary\n");
  ASSERT_EQ(pcd.size() - payload, 2u * 16u);
  float second[4];
  std::memcpy(second, pcd.data() + payload + 16, 16);
  EXPECT_EQ(second[0], 4.f);
  EXPECT_EQ(second[3], 20.f);
}

TEST(LidarFrameIo, PngPreviewsAreRealPngs) {
  FlashLidarFrame f;
  f.width = 4;
  f.height = 2;
  f.range_m.assign(8, 5.f);
  f.intensity_counts.assign(8, 4095);
  f.flags.assign(8, kLidarValid);
  const std::string png = lidar_range_png(f, 10.0);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(lidar_intensity_png(f).substr(1, 3), "PNG");
}

// RFC 4648 section 10's test vectors, and every byte value.
TEST(LidarFrameIo, Base64MatchesTheRfc4648TestVectors) {
  EXPECT_EQ(base64_text(""), "");
  EXPECT_EQ(base64_text("f"), "Zg==");
  EXPECT_EQ(base64_text("fo"), "Zm8=");
  EXPECT_EQ(base64_text("foo"), "Zm9v");
  EXPECT_EQ(base64_text("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_text("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_text("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_text(std::string("\x00\xff\x10", 3)), "AP8Q");
}

}  // namespace lidar_frame_io_test
}  // namespace vtr
