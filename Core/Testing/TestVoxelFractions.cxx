// etf::VoxelFractions against a long-double reference written out by hand
// (explicit 2x2 inverse and determinant, the full log density with its 2 pi
// constant): on random mixtures and samples every sample must go to the
// component the reference picks, so the fractions agree to rounding of the
// sums. Then the rules: ties go to the lowest index, a singular component
// owns nothing, an empty mixture or zero weight gives zeros, 3D works.
#include "etfTestCheck.h"
#include "GaussianMixture.h"

#include <cmath>
#include <random>
#include <vector>

namespace
{
using etf_test::Check;

etf::GaussianComponent Component2(double weight, double mx, double my, double c00, double c01, double c11)
{
  etf::GaussianComponent c;
  c.Weight = weight;
  c.Mean = Eigen::Vector2d(mx, my);
  c.Covariance.resize(2, 2);
  c.Covariance << c00, c01, c01, c11;
  return c;
}

// The owner of x by the reference: argmax_j log(w_j N(x; mu_j, S_j)), first on ties.
int ReferenceOwner(const etf::GaussianMixture& mixture, const double* x)
{
  int best = -1;
  long double bestLog = -INFINITY;
  for (std::size_t j = 0; j < mixture.Size(); ++j)
  {
    const etf::GaussianComponent& c = mixture[j];
    const long double a = c.Covariance(0, 0), b = c.Covariance(0, 1), d = c.Covariance(1, 1);
    const long double det = a * d - b * b;
    const long double dx = x[0] - c.Mean[0], dy = x[1] - c.Mean[1];
    const long double q = (d * dx * dx - 2.0L * b * dx * dy + a * dy * dy) / det;
    const long double l = std::log(static_cast<long double>(c.Weight)) -
      std::log(2.0L * 3.14159265358979323846264338327950288L) - 0.5L * std::log(det) - 0.5L * q;
    if (l > bestLog)
    {
      bestLog = l;
      best = static_cast<int>(j);
    }
  }
  return best;
}

void RandomMixtures()
{
  std::mt19937 random(20261215);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  int mismatches = 0;
  for (int trial = 0; trial < 50; ++trial)
  {
    etf::GaussianMixture mixture(2);
    const int k = 1 + trial % 7;
    for (int j = 0; j < k; ++j)
    {
      const double r0 = 0.05 + 0.5 * unit(random), r1 = 0.05 + 0.5 * unit(random);
      const double angle = 3.14159 * unit(random), c = std::cos(angle), s = std::sin(angle);
      mixture.Add(Component2(0.05 + unit(random), 4.0 * unit(random), 4.0 * unit(random),
        r0 * r0 * c * c + r1 * r1 * s * s, (r0 * r0 - r1 * r1) * c * s, r0 * r0 * s * s + r1 * r1 * c * c));
    }
    etf::WeightedSamples samples;
    std::vector<double> expected(k, 0.0);
    double total = 0.0;
    for (int i = 0; i < 400; ++i)
    {
      const double x[2] = { -1.0 + 6.0 * unit(random), -1.0 + 6.0 * unit(random) };
      const double w = std::floor(100.0 * unit(random)); // voxel counts, some zero
      samples.Add(x, w);
      expected[ReferenceOwner(mixture, x)] += w;
      total += w;
    }
    const std::vector<double> fractions = etf::VoxelFractions(mixture, samples);
    Check(fractions.size() == static_cast<std::size_t>(k), "one fraction per component");
    double sum = 0.0;
    for (int j = 0; j < k && j < static_cast<int>(fractions.size()); ++j)
    {
      const double difference = std::fabs(fractions[j] - expected[j] / total);
      worst = std::max(worst, difference);
      mismatches += difference > 1e-12 ? 1 : 0;
      sum += fractions[j];
    }
    Check(std::fabs(sum - 1.0) < 1e-12, "the fractions sum to 1", sum);
  }
  Check(mismatches == 0, "every fraction as the reference's (worst difference)", worst);
}

void Rules()
{
  // Two identical components: the first owns everything.
  etf::GaussianMixture twins(2);
  twins.Add(Component2(0.5, 0.0, 0.0, 1.0, 0.0, 1.0));
  twins.Add(Component2(0.5, 0.0, 0.0, 1.0, 0.0, 1.0));
  etf::WeightedSamples samples;
  const double points[3][2] = { { 0.0, 0.0 }, { 3.0, -1.0 }, { -2.0, 5.0 } };
  for (const auto& p : points)
  {
    samples.Add(p, 2.0);
  }
  std::vector<double> f = etf::VoxelFractions(twins, samples);
  Check(f.size() == 2 && f[0] == 1.0 && f[1] == 0.0, "a tie goes to the lowest index");

  // The weight decides between equal shapes: 0.9 N owns every point.
  etf::GaussianMixture weighted(2);
  weighted.Add(Component2(0.1, 0.0, 0.0, 1.0, 0.0, 1.0));
  weighted.Add(Component2(0.9, 0.0, 0.0, 1.0, 0.0, 1.0));
  f = etf::VoxelFractions(weighted, samples);
  Check(f.size() == 2 && f[1] == 1.0, "the larger weight owns equal shapes");

  // The weights of the samples: 1 of 3 points near the second component,
  // weighted 6 of 10 in all.
  etf::GaussianMixture apart(2);
  apart.Add(Component2(0.5, 0.0, 0.0, 1.0, 0.0, 1.0));
  apart.Add(Component2(0.5, 10.0, 10.0, 1.0, 0.0, 1.0));
  etf::WeightedSamples counts;
  const double near0[2] = { 0.5, 0.0 }, near0b[2] = { -0.5, 1.0 }, near1[2] = { 9.0, 10.5 };
  counts.Add(near0, 1.0);
  counts.Add(near0b, 3.0);
  counts.Add(near1, 6.0);
  f = etf::VoxelFractions(apart, counts);
  Check(f.size() == 2 && std::fabs(f[0] - 0.4) < 1e-15 && std::fabs(f[1] - 0.6) < 1e-15,
    "fractions weighted by the sample counts", f.size() == 2 ? f[1] : -1.0, 0.6);

  // A singular component owns nothing, even where it is centred.
  etf::GaussianMixture singular(2);
  singular.Add(Component2(0.5, 0.0, 0.0, 1.0, 1.0, 1.0));
  singular.Add(Component2(0.5, 10.0, 10.0, 1.0, 0.0, 1.0));
  f = etf::VoxelFractions(singular, samples);
  Check(f.size() == 2 && f[0] == 0.0 && f[1] == 1.0, "a singular component owns nothing");

  // Nothing to share: zeros, one per component.
  f = etf::VoxelFractions(etf::GaussianMixture(2), samples);
  Check(f.empty(), "an empty mixture: no fraction");
  etf::WeightedSamples empty;
  f = etf::VoxelFractions(apart, empty);
  Check(f.size() == 2 && f[0] == 0.0 && f[1] == 0.0, "no samples: zeros");

  // Three dimensions: the nearest of two unit Gaussians along z.
  etf::GaussianMixture solid(3);
  for (double z : { 0.0, 4.0 })
  {
    etf::GaussianComponent c;
    c.Weight = 0.5;
    c.Mean = Eigen::Vector3d(0.0, 0.0, z);
    c.Covariance = Eigen::MatrixXd::Identity(3, 3);
    solid.Add(c);
  }
  etf::WeightedSamples volume;
  volume.Dimension = 3;
  const double a[3] = { 0.0, 0.0, 1.9 }, b[3] = { 0.0, 0.0, 2.1 }, c[3] = { 1.0, 1.0, 3.0 };
  volume.Add(a, 1.0);
  volume.Add(b, 1.0);
  volume.Add(c, 2.0);
  f = etf::VoxelFractions(solid, volume);
  Check(f.size() == 2 && f[0] == 0.25 && f[1] == 0.75, "three dimensions");
}
} // namespace

int main()
{
  RandomMixtures();
  Rules();
  return ETF_TEST_RESULT();
}
