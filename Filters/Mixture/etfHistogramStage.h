// Private helper of vtkGMMHistogramFilter: runs its internal
// vtkETFFeatureHistogram on a shallow copy of the filter's input, so that the
// histogram is recomputed only when the input or a histogram setting changed
// (a change of a fit setting or of the input model refits only), collects
// what the histogram reports (its errors become the filter's) and converts
// its samples table into the fitter's weighted samples once per histogram.
#ifndef etfHistogramStage_h
#define etfHistogramStage_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "GaussianMixture.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkETFFeatureHistogram;
class vtkImageData;
class vtkInformation;

namespace etf_filters
{
class MessageRelay;

class HistogramStage
{
public:
  /// owner receives the histogram's progress as the first 30% of its own.
  explicit HistogramStage(vtkAlgorithm* owner);
  ~HistogramStage();
  HistogramStage(const HistogramStage&) = delete;
  HistogramStage& operator=(const HistogramStage&) = delete;

  vtkETFFeatureHistogram* GetHistogram() const { return this->Histogram; }
  /// Replaces the histogram filter (its settings copied from the current one).
  void SetHistogram(vtkETFFeatureHistogram* histogram);

  /// Brings the histogram up to date with input (arrays chosen by
  /// arrayInformation, the owner's input array 0). False when it failed;
  /// errors and warnings hold the histogram's messages either way.
  bool Update(vtkImageData* input, vtkInformation* arrayInformation);
  /// For an owner without input on this piece: the histogram takes part in
  /// the distributed agreement as a failed piece (see
  /// vtkETFFeatureHistogram::TakePartWithoutInput); its messages are kept
  /// in errors and warnings. The next Update copies its input again.
  void TakePartWithoutInput();
  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }

  /// The samples (bin centroids weighted by counts) of the last histogram.
  const etf::WeightedSamples& GetSamples() const { return this->Samples; }

private:
  void Attach();

  vtkSmartPointer<vtkETFFeatureHistogram> Histogram;
  vtkSmartPointer<MessageRelay> Relay;
  vtkSmartPointer<vtkImageData> InputCopy;
  vtkImageData* CopiedInput = nullptr;
  vtkMTimeType CopyTime = 0;
  vtkMTimeType ArrayInformationTime = 0;
  vtkMTimeType SamplesTime = 0;
  etf::WeightedSamples Samples;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};
} // namespace etf_filters

#endif
