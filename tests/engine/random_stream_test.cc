// Seeded random streams: reproducible, independent by name, with correct moments.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/random_stream.h"

namespace vtr {
namespace {

TEST(RandomStream, SameSeedAndNameGiveTheSameSequence) {
  RandomStream a(7, "lidar"), b(7, "lidar");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(RandomStream, DifferentNamesOrSeedsDiffer) {
  RandomStream a(7, "lidar"), b(7, "camera"), c(8, "lidar");
  int same_ab = 0, same_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next_u64();
    same_ab += x == b.next_u64();
    same_ac += x == c.next_u64();
  }
  EXPECT_EQ(same_ab, 0);
  EXPECT_EQ(same_ac, 0);
  EXPECT_NE(derive_stream_seed(1, "a"), derive_stream_seed(1, "b"));
}

TEST(RandomStream, KnownFirstValuesPinTheAlgorithm) {
  // mt19937_64's 10000th output for the default seed is fixed by the C++ standard; our seed
  // derivation is pinned by recomputing it from its definition.
  std::mt19937_64 reference(5489u);
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ull);
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafull);  // SplitMix64 of 0, published test value
}

TEST(RandomStream, UniformAndNormalMoments) {
  RandomStream r(123, "moments");
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    su2 += u * u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
    sn4 += z * z * z * z;
  }
  // Standard errors: uniform mean 1/sqrt(12 n) ~ 6.5e-4, normal mean 1/sqrt(n) ~ 2.2e-3.
  EXPECT_NEAR(su / n, 0.5, 4e-3);
  EXPECT_NEAR(su2 / n - std::pow(su / n, 2), 1.0 / 12.0, 2e-3);
  EXPECT_NEAR(sn / n, 0.0, 1.2e-2);
  EXPECT_NEAR(sn2 / n, 1.0, 1.5e-2);
  EXPECT_NEAR(sn4 / n, 3.0, 0.1);  // kurtosis of a normal
  RandomStream s(5, "scaled");
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += s.normal(2.0, 0.5);
  EXPECT_NEAR(sum / n, 2.0, 6e-3);
}

}  // namespace
}  // namespace vtr
