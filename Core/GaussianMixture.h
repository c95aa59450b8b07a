// Plain C++ (no VTK): a d-dimensional Gaussian mixture over weighted samples.
#ifndef etf_GaussianMixture_h
#define etf_GaussianMixture_h

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

namespace etf
{

/// Points with non-negative weights, e.g. the centres of non-empty histogram
/// bins weighted by their counts. Coordinates are row-major: point i is
/// Coordinates[i*Dimension .. i*Dimension+Dimension-1].
struct WeightedSamples
{
  int Dimension = 2;
  std::vector<double> Coordinates;
  std::vector<double> Weights;

  std::size_t Size() const { return Weights.size(); }
  const double* Point(std::size_t i) const { return Coordinates.data() + i * Dimension; }
  double TotalWeight() const;
  void Add(const double* point, double weight);
};

/// One mixture component. A Locked component keeps Weight, Mean and
/// Covariance bit-identical through EM and greedy insertion.
struct GaussianComponent
{
  double Weight = 1.0;
  Eigen::VectorXd Mean;
  Eigen::MatrixXd Covariance;
  bool Locked = false;
};

class GaussianMixture
{
public:
  explicit GaussianMixture(int dimension = 2)
    : Dimension(dimension)
  {
  }

  int GetDimension() const { return this->Dimension; }
  std::size_t Size() const { return this->Components.size(); }
  bool Empty() const { return this->Components.empty(); }

  std::vector<GaussianComponent>& GetComponents() { return this->Components; }
  const std::vector<GaussianComponent>& GetComponents() const { return this->Components; }
  GaussianComponent& operator[](std::size_t j) { return this->Components[j]; }
  const GaussianComponent& operator[](std::size_t j) const { return this->Components[j]; }
  void Add(const GaussianComponent& component) { this->Components.push_back(component); }

  /// log N(x | mean_j, cov_j), without the weight (GaussianWhitening). -inf
  /// for a singular or non-finite covariance, or sizes that disagree.
  double ComponentLogDensity(std::size_t j, const double* x) const;
  /// log sum_j w_j N(x | mean_j, cov_j), computed with log-sum-exp.
  double LogDensity(const double* x) const;
  /// Weighted mean log-likelihood of samples (sum w_i log p(x_i) / sum w_i).
  double MeanLogLikelihood(const WeightedSamples& samples) const;
  /// Number of free parameters (for BIC): locked components contribute none.
  int FreeParameterCount() const;

private:
  int Dimension;
  std::vector<GaussianComponent> Components;
};

/// Per component j, the fraction of the samples' total weight held by the
/// samples where w_j N(x; mean_j, cov_j) is the largest over all components
/// (ties: the lowest j; a component with a singular covariance owns nothing
/// unless every one is singular). With histogram bin centres weighted by
/// their voxel counts: the fraction of the voxels each component "owns".
/// All zeros for an empty mixture or a zero total weight. One LLT per
/// component (GaussianWhitening, as ComponentLogDensity), then
/// O(samples x components) triangular solves. vtkGMMHistogramFilter's
/// VoxelFraction column and the histogram editor's readout both use it.
std::vector<double> VoxelFractions(const GaussianMixture& mixture, const WeightedSamples& samples);

} // namespace etf

#endif
