// TimeSeries interpolation and after-end policy.
#include <gtest/gtest.h>

#include "records/time_series.hpp"

using mdem::records::TimeSeries;

// Values are small integers and halves, exact in binary: 1e-12 only absorbs the
// rounding of (t − t0)/dt.
constexpr double exact = 1e-12;

TEST(TimeSeries, InterpolatesLinearlyBetweenSamples) {
  const TimeSeries ts{1.0, 0.5, {0.0, 2.0, -2.0}, TimeSeries::AfterEnd::zero};
  EXPECT_NEAR(ts.at(1.0), 0.0, exact);
  EXPECT_NEAR(ts.at(1.25), 1.0, exact);
  EXPECT_NEAR(ts.at(1.5), 2.0, exact);
  EXPECT_NEAR(ts.at(1.875), -1.0, exact);
  EXPECT_NEAR(ts.at(2.0), -2.0, exact);
  EXPECT_NEAR(ts.end_time(), 2.0, exact);
}

TEST(TimeSeries, ZeroPolicyIsZeroOutside) {
  const TimeSeries ts{1.0, 0.5, {3.0, 2.0, 5.0}, TimeSeries::AfterEnd::zero};
  EXPECT_EQ(ts.at(0.5), 0.0);
  EXPECT_EQ(ts.at(2.01), 0.0);
  EXPECT_EQ(ts.at(1e9), 0.0);
}

TEST(TimeSeries, HoldLastPolicyHoldsEndValues) {
  const TimeSeries ts{1.0, 0.5, {3.0, 2.0, 5.0}, TimeSeries::AfterEnd::hold_last};
  EXPECT_EQ(ts.at(0.0), 3.0);
  EXPECT_EQ(ts.at(2.01), 5.0);
  EXPECT_EQ(ts.at(100.0), 5.0);
}

TEST(TimeSeries, EndTimeComputedAnotherWayIsInside) {
  // 0.1·3 ≠ 0.3 in binary; the last sample must still be returned there.
  const TimeSeries ts{0.0, 0.1, {1.0, 1.0, 1.0, 7.0}, TimeSeries::AfterEnd::zero};
  EXPECT_NEAR(ts.at(0.3), 7.0, exact);
  EXPECT_NEAR(ts.at(0.1 + 0.2), 7.0, exact);
}

TEST(TimeSeries, EmptyIsZero) {
  const TimeSeries ts{};
  EXPECT_EQ(ts.at(0.0), 0.0);
  EXPECT_EQ(ts.end_time(), 0.0);
}

TEST(TimeSeries, SingleSampleFollowsThePolicy) {
  TimeSeries ts{2.0, 0.0, {4.0}, TimeSeries::AfterEnd::zero};
  EXPECT_EQ(ts.at(2.0), 4.0);
  EXPECT_EQ(ts.at(3.0), 0.0);
  ts.after_end = TimeSeries::AfterEnd::hold_last;
  EXPECT_EQ(ts.at(3.0), 4.0);
}
