/**
 * @class   vtkPVGMMHistogramFilter
 * @brief   the class of ParaView's "Gaussian Mixture Histogram" filter proxy
 *
 * vtkPGMMHistogramFilter (the same histogram and fit on every rank) with what
 * ParaView's property panel needs:
 * - per feature axis, a custom range switch and the range as two properties
 *   (SetUseCustomRange0 / SetCustomRange0, ...), applied together so their
 *   order in a state file does not matter;
 * - the fitted ETF set as JSON text (GetTransferFunctionJSON, an information
 *   property), which the "Ellipsoidal Gaussian Volume" representation takes
 *   as its ETF Set property, and which is the same on every rank;
 * - the histogram image and the component table only on rank 0 (the others
 *   output empty ones): every rank holds the same global result, and views
 *   that gather pieces (spreadsheet, image view) must show it once;
 * - the component table's field data "ETFSetJSON" (on every rank, the
 *   others' tables otherwise empty): the set that rank fitted.
 */
#ifndef vtkPVGMMHistogramFilter_h
#define vtkPVGMMHistogramFilter_h

#include "vtkPGMMHistogramFilter.h"
#include "vtketfParaViewServerModule.h" // For export macro

#include <string> // For the JSON text

class VTKETFPARAVIEWSERVER_EXPORT vtkPVGMMHistogramFilter : public vtkPGMMHistogramFilter
{
public:
  static vtkPVGMMHistogramFilter* New();
  vtkTypeMacro(vtkPVGMMHistogramFilter, vtkPGMMHistogramFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Axis 0 uses CustomRange0 instead of the data range. Initially off. */
  void SetUseCustomRange0(bool custom) { this->SetCustomRange(0, custom, this->CustomRanges[0]); }
  /** The custom range of axis 0 (used when UseCustomRange0 is on). */
  void SetCustomRange0(double minimum, double maximum);
  /** Axis 1 uses CustomRange1 instead of the data range. Initially off. */
  void SetUseCustomRange1(bool custom) { this->SetCustomRange(1, custom, this->CustomRanges[1]); }
  /** The custom range of axis 1 (used when UseCustomRange1 is on). */
  void SetCustomRange1(double minimum, double maximum);

  /**
   * The fitted ETF set of the last execution as JSON text (vtkETFJSONWriter,
   * schema v2); "" before a successful fit.
   */
  const char* GetTransferFunctionJSON();

protected:
  vtkPVGMMHistogramFilter();
  ~vtkPVGMMHistogramFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPVGMMHistogramFilter(const vtkPVGMMHistogramFilter&) = delete;
  void operator=(const vtkPVGMMHistogramFilter&) = delete;

  void SetCustomRange(int axis, bool custom, const double range[2]);

  bool UseCustomRanges[2] = { false, false };
  double CustomRanges[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  std::string TransferFunctionJSON;
};

#endif
