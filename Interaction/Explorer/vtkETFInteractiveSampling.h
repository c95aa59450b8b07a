/**
 * @class   vtkETFInteractiveSampling
 * @brief   coarser ray sampling of a volume mapper while the user drags, full
 *          quality when the drag ends
 *
 * Observes any number of interaction sources (the histogram editor item, an
 * interactor style, ...) for vtkCommand::StartInteractionEvent and
 * EndInteractionEvent. While at least one interaction is under way the
 * mapper renders with SampleDistance = still distance x
 * InteractiveSampleDistanceFactor and ImageSampleDistance =
 * InteractiveImageSampleDistance (one ray per n x n pixels, upsampled), with
 * AutoAdjustSampleDistances off so the frame cost is what these say, not
 * what VTK's time-based estimate says; when the last one ends, the still
 * values (read from the mapper when the first interaction began) come back.
 * The object itself fires StartInteractionEvent / EndInteractionEvent at
 * those two moments, so a caller can defer work (thumbnails) to drag end.
 * Nested or overlapping interactions (two sources) count as one.
 */
#ifndef vtkETFInteractiveSampling_h
#define vtkETFInteractiveSampling_h

#include "vtkObject.h"
#include "vtkSmartPointer.h"                 // For vtkSmartPointer
#include "vtketfInteractionExplorerModule.h" // For export macro

#include <vector> // For std::vector

class vtkGPUVolumeRayCastMapper;

class VTKETFINTERACTIONEXPLORER_EXPORT vtkETFInteractiveSampling : public vtkObject
{
public:
  static vtkETFInteractiveSampling* New();
  vtkTypeMacro(vtkETFInteractiveSampling, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The mapper whose sampling is coarsened during interaction. */
  void SetMapper(vtkGPUVolumeRayCastMapper* mapper);
  vtkGPUVolumeRayCastMapper* GetMapper();

  /** Sample distance multiplier while interacting (>= 1). Initial value 2. */
  vtkSetClampMacro(InteractiveSampleDistanceFactor, double, 1.0, 64.0);
  vtkGetMacro(InteractiveSampleDistanceFactor, double);
  /** Image sample distance while interacting (>= 1 pixel). Initial value 2. */
  vtkSetClampMacro(InteractiveImageSampleDistance, float, 1.0f, 16.0f);
  vtkGetMacro(InteractiveImageSampleDistance, float);

  /** Observe source's StartInteractionEvent / EndInteractionEvent. */
  void AddInteractionSource(vtkObject* source);
  /** Stop observing every source. */
  void RemoveAllInteractionSources();

  /** Begin one interaction (what a source's StartInteractionEvent calls). */
  void StartInteraction();
  /** End one interaction; the last one restores the still sampling. */
  void EndInteraction();
  /** True between the first StartInteraction and the matching last EndInteraction. */
  bool GetInteracting() const { return this->Depth > 0; }
  /** The still (full quality) sample distance: the mapper's, outside interaction. */
  double GetStillSampleDistance();
  /** Interactions begun since construction. */
  vtkGetMacro(NumberOfInteractions, int);

protected:
  vtkETFInteractiveSampling();
  ~vtkETFInteractiveSampling() override;

  double InteractiveSampleDistanceFactor = 2.0;
  float InteractiveImageSampleDistance = 2.0f;
  int NumberOfInteractions = 0;

private:
  vtkETFInteractiveSampling(const vtkETFInteractiveSampling&) = delete;
  void operator=(const vtkETFInteractiveSampling&) = delete;

  struct Source
  {
    vtkSmartPointer<vtkObject> Object; // kept alive while observed
    unsigned long Start;
    unsigned long End;
  };
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> Mapper;
  std::vector<Source> Sources;
  int Depth = 0;
  double StillSampleDistance = 0.0;
  float StillImageSampleDistance = 1.0f;
  vtkTypeBool StillAutoAdjust = 0;
};

#endif
