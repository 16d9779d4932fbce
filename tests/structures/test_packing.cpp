// Packings: density, overlap, sizes, determinism and region filters (docs/structures.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "mdem/input_error.hpp"
#include "structures/measure.hpp"
#include "structures/packing.hpp"

namespace ms = mdem::structures;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const double kTriangularFraction = std::numbers::pi / (2.0 * std::sqrt(3.0));  // 0.9069

}  // namespace

TEST(Rng, MatchesTheStandardsTenThousandthDraw) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489) is
  // 9981545732273789042; our mapping takes its top 53 bits, exactly, so packings are portable.
  ms::Rng rng(5489);
  for (int i = 0; i < 9999; ++i) rng.uniform();
  EXPECT_EQ(rng.uniform(), static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
}

TEST(TriangularPacking, FractionIsPiOverTwoRootThree) {
  const double d = 0.01;
  const ms::Discs discs = ms::triangular(ms::Region::rectangle(0.0, 0.0, 1.0, 1.0), d);
  // The window spans whole lattice periods (d along x, 2 rows = √3·d along z) from a disc
  // centre, so it holds exactly π/(2√3) of its area; the clipped-area quadrature is good to
  // 1e-6 per disc, so 1e-5 is ample.
  const double h = d * std::sqrt(3.0) / 2.0;
  const ms::Rect window{0.5 * d + 5 * d, 0.5 * d + 4 * h, 0.5 * d + 85 * d, 0.5 * d + 4 * h + 46 * 2 * h};
  const double phi = ms::packing_fraction(discs, window);
  EXPECT_NEAR(phi, kTriangularFraction, 1e-5);
  RecordProperty("phi", std::to_string(phi));
}

TEST(TriangularPacking, DiscsTouchAndDoNotOverlap) {
  const double d = 0.02;
  const ms::Discs discs = ms::triangular(ms::Region::rectangle(0.0, 0.0, 0.5, 0.4), d, ms::Keep::whole);
  // Lattice positions are computed from integer indices: overlaps are round-off (~1e-15).
  EXPECT_LT(ms::max_overlap_ratio(discs), 1e-9);
  // Row 0 touches the bottom, an even row's first disc the left side, and every disc lies
  // inside the rectangle (Keep::whole).
  EXPECT_DOUBLE_EQ(discs.z[0], 0.5 * d);
  EXPECT_DOUBLE_EQ(discs.x[0], 0.5 * d);
  for (std::size_t i = 0; i < discs.size(); ++i) {
    EXPECT_GE(discs.x[i] - discs.radius[i], -1e-12);
    EXPECT_LE(discs.x[i] + discs.radius[i], 0.5 + 1e-12);
    EXPECT_LE(discs.z[i] + discs.radius[i], 0.4 + 1e-12);
  }
  // An interior disc has six neighbours at exactly d.
  std::size_t mid = 0;  // the disc nearest the middle of the rectangle
  for (std::size_t i = 0; i < discs.size(); ++i)
    if (std::hypot(discs.x[i] - 0.25, discs.z[i] - 0.2) < std::hypot(discs.x[mid] - 0.25, discs.z[mid] - 0.2)) mid = i;
  int touching = 0;
  for (std::size_t j = 0; j < discs.size(); ++j)
    if (j != mid && std::abs(std::hypot(discs.x[j] - discs.x[mid], discs.z[j] - discs.z[mid]) - d) < 1e-12) ++touching;
  EXPECT_EQ(touching, 6);
}

TEST(RandomPacking, DenseInTheInterior) {
  const ms::SizeDistribution sizes = ms::SizeDistribution::uniform(0.005, 0.010);
  const auto t0 = std::chrono::steady_clock::now();
  const ms::Discs discs = ms::random(ms::Region::rectangle(0.0, 0.0, 1.0, 1.0), sizes, 1);
  const double t = seconds_since(t0);
  // Interior window: one largest diameter in from the box, as docs/structures.md defines it.
  const double phi = ms::packing_fraction(discs, ms::Rect{0.0, 0.0, 1.0, 1.0}.inset(sizes.largest()));
  EXPECT_GE(phi, 0.80);
  RecordProperty("discs", static_cast<int>(discs.size()));
  RecordProperty("phi", std::to_string(phi));
  RecordProperty("seconds", std::to_string(t));
  std::printf("random 5-10 mm, 1 m x 1 m: %zu discs, phi %.4f, %.3f s\n", discs.size(), phi, t);
}

TEST(RandomPacking, DenseForAWideGrading) {
  // A sieve curve 4–16 mm by mass: smaller discs fill the pores of larger ones.
  ms::SizeDistribution sizes;
  sizes.grading_diameter = {0.004, 0.008, 0.016};
  sizes.grading_passing = {0.0, 0.4, 1.0};
  const ms::Discs discs = ms::random(ms::Region::rectangle(0.0, 0.0, 0.8, 0.8), sizes, 3);
  const double phi = ms::packing_fraction(discs, ms::Rect{0.0, 0.0, 0.8, 0.8}.inset(sizes.largest()));
  EXPECT_GE(phi, 0.80);
  std::printf("random graded 4-16 mm: %zu discs, phi %.4f\n", discs.size(), phi);
}

TEST(RandomPacking, NoOverlapAboveOnePercent) {
  const ms::Discs discs = ms::random(ms::Region::rectangle(0.0, 0.0, 0.6, 0.6), ms::SizeDistribution::uniform(0.005, 0.010), 7);
  // Each disc is placed tangent to two others and checked against its neighbours, so the
  // deepest overlap is round-off; the requirement is 1% of the smaller radius.
  const double overlap = ms::max_overlap_ratio(discs);
  EXPECT_LE(overlap, 0.01);
  EXPECT_LT(overlap, 1e-9);
}

TEST(RandomPacking, DiametersFollowTheDistribution) {
  const ms::SizeDistribution sizes = ms::SizeDistribution::uniform(0.005, 0.010);
  const ms::Discs discs = ms::random(ms::Region::rectangle(0.0, 0.0, 0.8, 0.8), sizes, 11);
  double mean = 0.0;
  for (double r : discs.radius) {
    EXPECT_GE(2.0 * r, 0.005 * (1.0 - 1e-12));
    EXPECT_LE(2.0 * r, 0.010 * (1.0 + 1e-12));
    mean += 2.0 * r;
  }
  mean /= static_cast<double>(discs.size());
  // ~10^4 uniform draws: standard error 1.4e-3/√10^4 ≈ 1.5e-5 m; the few discs sized to wide
  // gaps (< 1%, all ≤ d_max) shift the mean by < 2e-5 m. 1e-4 m (1.3%) is a safe bound.
  EXPECT_NEAR(mean, 0.0075, 1e-4);
}

TEST(RandomPacking, GradingPassingByMass) {
  ms::SizeDistribution sizes;
  sizes.grading_diameter = {0.004, 0.008, 0.016};
  sizes.grading_passing = {0.0, 0.4, 1.0};
  ms::DiameterSampler sample(sizes);
  ms::Rng rng(5);
  double below = 0.0, total = 0.0, sum = 0.0;
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double d = sample(rng);
    sum += d;
    total += d * d;
    if (d <= 0.008) below += d * d;
  }
  // Area (2D mass) fraction passing 8 mm is 0.4 by construction; 2·10^5 draws give a
  // standard error of about 2e-3, so 1e-2 is five sigma.
  EXPECT_NEAR(below / total, 0.4, 1e-2);
  // The number-mean diameter matches SizeDistribution::mean(); the spread of d is ~3 mm, so
  // the standard error is 3e-3/√(2·10^5) ≈ 7e-6 m and 3.5e-5 m is five sigma.
  EXPECT_NEAR(sum / n, sizes.mean(), 3.5e-5);
}

TEST(RandomPacking, SameSeedSameDiscsOtherSeedOther) {
  const ms::Region box = ms::Region::rectangle(0.0, 0.0, 0.3, 0.3);
  const ms::SizeDistribution sizes = ms::SizeDistribution::uniform(0.005, 0.010);
  const ms::Discs a = ms::random(box, sizes, 42), b = ms::random(box, sizes, 42), c = ms::random(box, sizes, 43);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_NE(a.radius, c.radius);
}

TEST(PolygonFill, StaysInsideThePolygon) {
  // An L-shaped hexagon with a sloping edge.
  const ms::Region poly{{{0.0, 0.0}, {0.6, 0.0}, {0.6, 0.2}, {0.25, 0.35}, {0.25, 0.5}, {0.0, 0.5}}};
  const ms::Discs tri = ms::triangular(poly, 0.01);
  const ms::Discs rnd = ms::random(poly, ms::SizeDistribution::uniform(0.005, 0.010), 1);
  const ms::Discs whole = ms::random(poly, ms::SizeDistribution::uniform(0.005, 0.010), 1, ms::Keep::whole);
  for (const ms::Discs* d : {&tri, &rnd, &whole}) {
    ASSERT_GT(d->size(), 1000u);
    for (std::size_t i = 0; i < d->size(); ++i) EXPECT_TRUE(poly.contains({d->x[i], d->z[i]}, 1e-12));
  }
  for (std::size_t i = 0; i < whole.size(); ++i)
    EXPECT_GE(poly.boundary_distance({whole.x[i], whole.z[i]}), whole.radius[i] * (1.0 - 1e-9));
  // The fill reaches the polygon: its disc area is close to φ·A (edge losses ~ perimeter·d/2).
  double area = 0.0;
  for (double r : rnd.radius) area += std::numbers::pi * r * r;
  EXPECT_GT(area / poly.area(), 0.75);
}

TEST(PolygonFill, RejectsBadInput) {
  EXPECT_THROW(ms::triangular(ms::Region::rectangle(0, 0, 1, 1), -0.01), mdem::InputError);
  EXPECT_THROW(ms::random(ms::Region::rectangle(0, 0, 1, 1), ms::SizeDistribution::uniform(0.01, 0.005), 1),
               mdem::InputError);
  EXPECT_THROW(ms::random(ms::Region{{{0, 0}, {1, 0}}}, ms::SizeDistribution::uniform(0.005, 0.01), 1),
               mdem::InputError);
}
