// The sample statistics of pipelines/pipeline_config.h against sorting by hand.
#include "pipelines/pipeline_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vtr {
namespace pipeline_config_test {

TEST(PipelineStatistics, NearestRankPercentilesMatchTheSortedSample) {
  std::vector<double> v;
  for (int k = 0; k < 101; ++k) v.push_back(std::fmod(37.0 * k, 101.0));  // 0..100 shuffled
  EXPECT_EQ(percentile_of(v, 0.5), 50.0);   // the 51st smallest of 101
  EXPECT_EQ(percentile_of(v, 0.95), 95.0);  // ceil(95.95) = 96th smallest
  EXPECT_EQ(p95_of(v), 95.0);
  EXPECT_EQ(percentile_of(v, 1.0), 100.0);
  EXPECT_EQ(percentile_of(v, 0.001), 0.0);                   // rank 1
  EXPECT_EQ(percentile_of({3.0, 1.0, 2.0, 4.0}, 0.5), 2.0);  // ceil(2) = 2nd smallest
  EXPECT_EQ(percentile_of({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(mean_of({1.0, 2.0, 6.0}), 3.0);
  EXPECT_EQ(mean_of({}), 0.0);
}

}  // namespace pipeline_config_test
}  // namespace vtr
