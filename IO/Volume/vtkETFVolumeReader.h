/**
 * @class   vtkETFVolumeReader
 * @brief   reads a volume in any format VTK reads, chosen from the file name
 *
 * The explorer opens "any volume": this reader picks VTK's reader for the
 * name it is given and passes its image through:
 *   .nrrd .nhdr            vtkNrrdReader
 *   .vti                   vtkXMLImageDataReader
 *   .mha .mhd              vtkMetaImageReader
 *   .nii .nii.gz .hdr .img vtkNIFTIImageReader
 *   a folder, .dcm         vtkDICOMImageReader (a folder of slices, or one file)
 *   .vtk                   vtkStructuredPointsReader (legacy STRUCTURED_POINTS)
 * (GetSupportedExtensions gives this list for usage texts and messages.)
 * Extensions are matched without regard to case. An unknown extension, a file
 * that does not exist, a file the chosen reader fails on, or an image without
 * point scalars or with fewer than one voxel gives one vtkErrorMacro naming
 * the file and the reason (the inner reader's own message is folded into it)
 * and an empty output; never a crash. The whole volume is read (these
 * formats have no cheap sub-extent reads worth the pipeline's streaming).
 */
#ifndef vtkETFVolumeReader_h
#define vtkETFVolumeReader_h

#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"       // For vtkSmartPointer
#include "vtkTimeStamp.h"          // For vtkTimeStamp
#include "vtketfIOVolumeModule.h" // For export macro

#include <string> // For std::string

class vtkImageData;

class VTKETFIOVOLUME_EXPORT vtkETFVolumeReader : public vtkImageAlgorithm
{
public:
  static vtkETFVolumeReader* New();
  vtkTypeMacro(vtkETFVolumeReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The file (or DICOM folder) to read. */
  vtkSetStringMacro(FileName);
  /** The file (or DICOM folder) to read. */
  vtkGetStringMacro(FileName);

  /**
   * The format the file name selects ("NRRD", "VTI", "MetaImage", "NIfTI",
   * "DICOM", "legacy VTK"), or nullptr when no known format matches.
   */
  static const char* FormatForFileName(const char* fileName);
  /**
   * The extensions FormatForFileName knows, for usage texts: ".nrrd .nhdr
   * ... .vtk or a DICOM folder" (the one list; static storage).
   */
  static const char* GetSupportedExtensions();
  /** The format of the last successful read ("" before one). */
  const char* GetFormatName() { return this->FormatName.c_str(); }

protected:
  vtkETFVolumeReader();
  ~vtkETFVolumeReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkETFVolumeReader(const vtkETFVolumeReader&) = delete;
  void operator=(const vtkETFVolumeReader&) = delete;

  bool ReadVolume();

  std::string FormatName;
  vtkSmartPointer<vtkImageData> Volume;
  vtkTimeStamp ReadTime; // when the current FileName was last tried
};

#endif
