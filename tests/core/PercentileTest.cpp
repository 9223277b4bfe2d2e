// The one percentile definition: numpy's default (linear between closest ranks), so an even
// count's median is the mean of the middle two wherever Trellis reports one.
#include <gtest/gtest.h>

#include "trellis/core/Percentile.hpp"

using namespace trellis;

TEST(Percentile, InterpolatesBetweenRanks) {
  EXPECT_FALSE(percentile({}, 0.5).has_value());
  EXPECT_DOUBLE_EQ(*percentile({7.0}, 0.99), 7.0);
  EXPECT_DOUBLE_EQ(*percentile({4, 1, 3, 2}, 0.5), 2.5);  // unsorted input
  EXPECT_DOUBLE_EQ(*percentile({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(*percentile({1, 2, 3, 4}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(*percentile({1, 2, 3, 4}, 7.0), 4.0);  // clamped
  std::vector<double> hundredAndOne;
  for (int i = 0; i <= 100; ++i) hundredAndOne.push_back(i);
  EXPECT_DOUBLE_EQ(*percentile(hundredAndOne, 0.90), 90.0);
  EXPECT_DOUBLE_EQ(*percentile(hundredAndOne, 0.99), 99.0);
  EXPECT_NEAR(*percentile({10, 20}, 0.9), 19.0, 1e-12);
}

TEST(Percentile, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  // Not the upper middle (what `trellis segment` printed before it used this definition).
  EXPECT_DOUBLE_EQ(median({40, 10, 30, 20}), 25.0);
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
  EXPECT_DOUBLE_EQ(median({1.25, 2.5, 3.75, 10}), *percentile({1.25, 2.5, 3.75, 10}, 0.5));
}
