// Intel's temporal filter (seed 001 Sec. IV-C): a hand-worked pixel track, convergence to a
// constant input against the closed form of the moving average, and each persistence mode on
// hand-made 8-frame validity histories.
#include "perception/depth_temporal_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtr {
namespace depth_temporal_filter_test {

cv::Mat pixel(std::uint16_t v) {
  return cv::Mat(1, 1, CV_16UC1, cv::Scalar(v));
}

int run(TemporalDepthFilter& f, std::uint16_t v) {
  return f.filter(pixel(v)).at<std::uint16_t>(0);
}

TEST(DepthTemporalFilter, HandWorkedPixelTrack) {
  // Defaults: alpha 0.4, delta 20, persistence 3 (valid in 2 of the last 4). History written
  // newest frame first.
  TemporalDepthFilter f;
  EXPECT_EQ(run(f, 100), 100);  // first data: stored 100; history 1
  EXPECT_EQ(run(f, 110), 104);  // |110 - 100| < 20: 0.4*110 + 0.6*100 = 104; history 11
  EXPECT_EQ(run(f, 0), 104);    // before: 11 -> 2 of the last 4 valid: filled; history 011
  EXPECT_EQ(run(f, 0), 104);    // before: 011 -> 2 valid: filled
  EXPECT_EQ(run(f, 0), 104);    // before: 0011 -> 2 valid: filled
  EXPECT_EQ(run(f, 0), 0);      // before: 0001(1) -> 1 of the last 4: not filled
  EXPECT_EQ(run(f, 115), 108);  // |115 - 104| < 20: 0.4*115 + 0.6*104 = 108.4 -> 108
}

TEST(DepthTemporalFilter, ANewSurfaceRestartsTheTrack) {
  TemporalDepthFilter f;
  EXPECT_EQ(run(f, 1000), 1000);
  EXPECT_EQ(run(f, 1010), 1004);  // 0.4*1010 + 0.6*1000
  EXPECT_EQ(run(f, 1500), 1500);  // step 496 >= 20: new track, older history dropped
  EXPECT_EQ(run(f, 0), 0);        // only 1 valid frame in the new track's last 4
  TemporalFilterParams p;
  p.smooth_delta = 10;
  TemporalDepthFilter g(p);
  run(g, 1000);
  EXPECT_EQ(run(g, 1010), 1010);  // a step of exactly delta is not smoothed (Intel: diff < delta)
}

TEST(DepthTemporalFilter, ConvergesToAConstantInput) {
  // Stored s_0 = 1000, then constant 1010: s_k = 1010 - 10 * 0.6^k (closed form of the average).
  TemporalDepthFilter f;
  cv::Mat first(4, 5, CV_16UC1, cv::Scalar(1000));
  const cv::Mat constant(4, 5, CV_16UC1, cv::Scalar(1010));
  f.filter(first);
  for (int k = 1; k <= 20; ++k) {
    const cv::Mat out = f.filter(constant);
    const double expected = 1010.0 - 10.0 * std::pow(0.6, k);
    double lo = 0, hi = 0;
    cv::minMaxLoc(out, &lo, &hi);
    ASSERT_EQ(lo, hi) << k;
    ASSERT_NEAR(lo, expected, 0.5 + 1e-3) << k;
    if (k >= 7) {
      ASSERT_EQ(lo, 1010.0) << k;  // 10 * 0.6^7 = 0.28 < 0.5
    }
  }
}

// Feeds 8 frames of a pixel, '1' = 500 units, '0' = no data (oldest first), then one frame
// without data; returns whether that frame was filled.
bool filled_after(int mode, const std::string& history) {
  TemporalFilterParams p;
  p.persistence_control = mode;
  TemporalDepthFilter f(p);
  for (const char c : history) run(f, c == '1' ? 500 : 0);
  const int v = run(f, 0);
  EXPECT_TRUE(v == 0 || v == 500) << v;
  return v == 500;
}

TEST(DepthTemporalFilter, PersistenceModesOnHandMadeHistories) {
  struct Case {
    const char* history;  // the 8 frames before, oldest first
    const char* filled;   // expected fill for modes 0..8, worked out by hand
  };
  // Counts over the last 2 / 3 / 4 / 5 / 8 frames decide modes 5 / 2 / 3 / 6 / (1, 4, 7).
  const Case cases[] = {
      {"11111111", "011111111"},  // 8/8 valid: every mode but 0
      {"11111110", "001111111"},  // 7/8: all but 8/8; last 2 "10", last 3 "110"
      {"11000000", "000010011"},  // only 2/8 old ones: 2/8, 1/8, always
      {"00001000", "000000111"},  // 1 valid 4 frames back: 1/last 5, 1/8, always
      {"00000101", "001111111"},  // last 2 "01", last 3 "101": all but 8/8
      {"00000010", "000001111"},  // last 2 "10": 1/2, 1/5, 1/8, always
      {"10000000", "000000011"},  // 8 frames back: 1/8, always
      {"00000000", "000000000"},  // never valid: nothing stored, nothing to fill
  };
  for (const Case& c : cases)
    for (int mode = 0; mode <= 8; ++mode)
      EXPECT_EQ(filled_after(mode, c.history), c.filled[mode] == '1')
          << "history " << c.history << " mode " << mode;
}

TEST(DepthTemporalFilter, PersistenceRuleOnBitHistories) {
  // bit 0 = previous frame.
  EXPECT_FALSE(temporal_persistence_allows(0, 0xFF));
  EXPECT_TRUE(temporal_persistence_allows(1, 0xFF));
  EXPECT_FALSE(temporal_persistence_allows(1, 0x7F));
  EXPECT_TRUE(temporal_persistence_allows(3, 0b1010));
  EXPECT_FALSE(temporal_persistence_allows(3, 0b10010));
  EXPECT_TRUE(temporal_persistence_allows(8, 0));
  EXPECT_THROW(temporal_persistence_allows(9, 0), std::invalid_argument);
}

TEST(DepthTemporalFilter, ResetAndParameterChecks) {
  TemporalDepthFilter f;
  run(f, 700);
  run(f, 700);
  f.reset();
  EXPECT_EQ(run(f, 0), 0);  // nothing stored after the reset
  TemporalFilterParams p;
  p.smooth_alpha = 1.5f;
  EXPECT_THROW(TemporalDepthFilter{p}, std::invalid_argument);
  p = {};
  p.smooth_delta = 0;
  EXPECT_THROW(TemporalDepthFilter{p}, std::invalid_argument);
  p = {};
  p.persistence_control = 9;
  EXPECT_THROW(TemporalDepthFilter{p}, std::invalid_argument);
  EXPECT_THROW(f.filter(cv::Mat(2, 2, CV_32FC1, cv::Scalar(1))), std::invalid_argument);
}

}  // namespace depth_temporal_filter_test
}  // namespace vtr
