/**
 * @class   vtkEllipsoidalGaussianVolumeRepresentation
 * @brief   ParaView's "Ellipsoidal Gaussian Volume" representation of image
 *          data: vtkImageVolumeRepresentation with the ETF ray caster
 *
 * The volume mapper is a vtkEllipsoidalGaussianVolumeMapper (the pattern of
 * ParaView's NVIDIA IndeX plugin: the constructor replaces VolumeMapper), so
 * everything the image volume representation forwards (the volume property:
 * shading, ambient / diffuse / specular, opacity unit distance, interpolation;
 * the scalar array; cropping; the outline shown while data is elsewhere)
 * applies. The ETF set is a property: its JSON text (vtkETFJSONReader schema
 * v2, as vtkPVGMMHistogramFilter's TransferFunctionJSON gives it), so that it
 * is saved in a ParaView state file and restored, and is the same on every
 * rank. An empty text draws nothing; a text that does not parse is an error
 * and keeps the previous set.
 *
 * Pieces (MPI): the representation asks for one ghost level more than the
 * view asks for and keeps it in the volume it renders, so the gradient
 * magnitude (a feature) and the shading normal of the voxels next to a
 * piece's border are those of the whole volume; rendering is restricted to
 * the piece's own cells by the mapper's cropping planes (the ghost cells
 * are read but not composited), and the view's ordered compositing is given
 * the owned bounds. User cropping (the Cropping property) is intersected with
 * the owned region. Documentation/paraview.md has the measured difference to
 * the serial picture and its causes.
 */
#ifndef vtkEllipsoidalGaussianVolumeRepresentation_h
#define vtkEllipsoidalGaussianVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h"                     // For the ETF set
#include "vtketfParaViewServerModule.h" // For export macro

#include <string> // For the JSON text

class vtkEllipsoidalGaussianTransferFunction;
class vtkEllipsoidalGaussianVolumeMapper;

class VTKETFPARAVIEWSERVER_EXPORT vtkEllipsoidalGaussianVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkEllipsoidalGaussianVolumeRepresentation* New();
  vtkTypeMacro(vtkEllipsoidalGaussianVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The ETF set as JSON text ("" draws nothing). A text that does not parse is an error. */
  void SetTransferFunctionJSON(const char* text);
  /** The ETF set's JSON text as last set successfully. */
  const char* GetTransferFunctionJSON() { return this->TransferFunctionJSON.c_str(); }
  /** The ETF set rendered (from the JSON text; never null). */
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();
  /** The mapper (for tests and for its counters). */
  vtkEllipsoidalGaussianVolumeMapper* GetEllipsoidalGaussianMapper();

  /**
   * vtkEllipsoidalGaussianVolumeMapper::SetIntegrationMode (ANALYTIC 0,
   * NUMERICAL 1, POINT_SAMPLED 2, ADAPTIVE 3: the mapper's and the XML's default).
   */
  void SetIntegrationMode(int mode);
  /** vtkEllipsoidalGaussianVolumeMapper::SetGradientMagnitudeSource (ON_THE_FLY 0, UPLOADED 1, AUTOMATIC 2). */
  void SetGradientMagnitudeSource(int source);
  /** vtkEllipsoidalGaussianVolumeMapper::SetEmptySpaceSkipping. */
  void SetEmptySpaceSkipping(bool skipping);
  /**
   * Distance between ray samples in world units; 0 (the initial value): from
   * the image spacing (the mapper's LockSampleDistanceToInputSpacing).
   * Automatic adjustment to the frame rate stays off, so that images compare.
   */
  void SetSampleDistance(double distance);
  /** User cropping (intersected with the piece's owned region). Hides the superclass's. */
  void SetCropping(int cropping);

protected:
  vtkEllipsoidalGaussianVolumeRepresentation();
  ~vtkEllipsoidalGaussianVolumeRepresentation() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void UpdateMapperParameters() override;

private:
  vtkEllipsoidalGaussianVolumeRepresentation(const vtkEllipsoidalGaussianVolumeRepresentation&) = delete;
  void operator=(const vtkEllipsoidalGaussianVolumeRepresentation&) = delete;

  vtkNew<vtkEllipsoidalGaussianTransferFunction> TransferFunction;
  std::string TransferFunctionJSON;
  bool UserCropping = false;
  // The bounds of the piece's own cells (no ghost cells), and whether the
  // rendered piece has ghost cells beyond them.
  double OwnedBounds[6] = { 0, -1, 0, -1, 0, -1 };
  bool HasGhostLayer = false;
};

#endif
