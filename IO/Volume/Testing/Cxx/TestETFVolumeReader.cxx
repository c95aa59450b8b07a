// vtkETFVolumeReader: one small volume (12 x 6 x 5 unsigned shorts, value
// x + 20 y + 200 z, anisotropic spacing) written in every format the reader
// knows (NRRD detached and attached, VTI, MetaImage .mha/.mhd, NIfTI .nii /
// .nii.gz, a DICOM folder of five slices and one .dcm slice, legacy .vtk),
// read back and compared voxel by voxel; then unknown, missing and broken
// files must each give exactly one error from the reader and an empty output.
#include "etfMessageObserver.h"
#include "etfTestCheck.h"

#include "vtkETFVolumeReader.h"
#include "vtkImageData.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStructuredPointsWriter.h"
#include "vtkUnsignedShortArray.h"
#include "vtkXMLImageDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// More than 9 along x: vtkNrrdReader takes a fastest axis of 9 or fewer for
// vector components.
const int Dims[3] = { 12, 6, 5 };
const double Spacing[3] = { 0.5, 0.75, 1.25 };

unsigned short Value(int x, int y, int z)
{
  return static_cast<unsigned short>(x + 20 * y + 200 * z);
}

vtkSmartPointer<vtkImageData> MakeVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Dims[0], Dims[1], Dims[2]);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  image->SetOrigin(1.0, 2.0, 3.0);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* scalars = vtkUnsignedShortArray::SafeDownCast(image->GetPointData()->GetScalars());
  scalars->SetName("density");
  for (int z = 0; z < Dims[2]; ++z)
    for (int y = 0; y < Dims[1]; ++y)
      for (int x = 0; x < Dims[0]; ++x)
        scalars->SetValue(x + Dims[0] * (y + Dims[1] * z), Value(x, y, z));
  return image;
}

std::vector<unsigned short> RawVoxels()
{
  std::vector<unsigned short> voxels;
  for (int z = 0; z < Dims[2]; ++z)
    for (int y = 0; y < Dims[1]; ++y)
      for (int x = 0; x < Dims[0]; ++x)
        voxels.push_back(Value(x, y, z));
  return voxels;
}

std::string NrrdHeader(const std::string& dataFile)
{
  std::string h = "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 12 6 5\n"
                  "spacings: 0.5 0.75 1.25\nendian: little\nencoding: raw\n";
  if (!dataFile.empty())
  {
    h += "data file: " + dataFile + "\n";
  }
  return h;
}

void WriteBytes(const std::string& name, const std::string& text, const void* data = nullptr,
  std::size_t size = 0)
{
  std::ofstream out(name, std::ios::binary);
  out << text;
  if (data)
  {
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
}

// A minimal DICOM slice, explicit VR little endian, that VTK's DICOMParser reads.
class DicomSlice
{
public:
  void Element(uint16_t group, uint16_t element, const char vr[2], const std::string& value)
  {
    std::string v = value;
    if (v.size() % 2)
    {
      v += (std::string(vr) == "UI") ? '\0' : ' ';
    }
    this->Tag(group, element);
    this->Bytes.append(vr, 2);
    this->U16(static_cast<uint16_t>(v.size()));
    this->Bytes += v;
  }
  void Short(uint16_t group, uint16_t element, uint16_t value)
  {
    this->Tag(group, element);
    this->Bytes.append("US", 2);
    this->U16(2);
    this->U16(value);
  }
  void Pixels(const unsigned short* data, std::size_t count)
  {
    this->Tag(0x7FE0, 0x0010);
    this->Bytes.append("OW", 2);
    this->U16(0);
    this->U32(static_cast<uint32_t>(2 * count));
    this->Bytes.append(reinterpret_cast<const char*>(data), 2 * count);
  }
  void Write(const std::string& name) const
  {
    std::string file(128, '\0');
    file += "DICM";
    WriteBytes(name, file + this->Bytes);
  }

private:
  void Tag(uint16_t g, uint16_t e)
  {
    this->U16(g);
    this->U16(e);
  }
  void U16(uint16_t v) { this->Bytes.append(reinterpret_cast<const char*>(&v), 2); }
  void U32(uint32_t v) { this->Bytes.append(reinterpret_cast<const char*>(&v), 4); }
  std::string Bytes;
};

void WriteDicomSlice(const std::string& name, int z, const std::vector<unsigned short>& voxels)
{
  DicomSlice s;
  s.Element(0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1");
  s.Element(0x0008, 0x0060, "CS", "CT");
  s.Element(0x0018, 0x0050, "DS", "1.25");
  s.Element(0x0020, 0x000E, "UI", "1.2.826.0.1.3680043.2.1125.1");
  s.Element(0x0020, 0x0013, "IS", std::to_string(z + 1));
  s.Element(0x0020, 0x0032, "DS", "1\\2\\" + std::to_string(3.0 + 1.25 * z));
  s.Element(0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0");
  s.Element(0x0020, 0x1041, "DS", std::to_string(3.0 + 1.25 * z));
  s.Short(0x0028, 0x0002, 1);
  s.Element(0x0028, 0x0004, "CS", "MONOCHROME2");
  s.Short(0x0028, 0x0010, static_cast<uint16_t>(Dims[1])); // rows
  s.Short(0x0028, 0x0011, static_cast<uint16_t>(Dims[0])); // columns
  // VTK 9.1's DICOM reader takes PixelSpacing's first value as the x spacing
  // (the standard orders it row spacing, column spacing): written as VTK reads it.
  s.Element(0x0028, 0x0030, "DS", "0.5\\0.75");
  s.Short(0x0028, 0x0100, 16);
  s.Short(0x0028, 0x0101, 16);
  s.Short(0x0028, 0x0102, 15);
  s.Short(0x0028, 0x0103, 0);
  // DICOM stores the top row first; VTK's y axis points up.
  std::vector<unsigned short> rows;
  for (int y = Dims[1] - 1; y >= 0; --y)
    for (int x = 0; x < Dims[0]; ++x)
      rows.push_back(voxels[x + Dims[0] * (y + static_cast<std::size_t>(Dims[1]) * z)]);
  s.Pixels(rows.data(), rows.size());
  s.Write(name);
}

// Reads name and compares it with the generated volume, voxel by voxel.
// With reversedSlices the slice order is the reverse of the written one:
// vtkDICOMImageReader stacks a folder's slices by descending position along
// the slice normal (DICOMAppHelper, ascending = false), on purpose in VTK.
void CheckRead(const std::string& name, const char* format, bool reversedSlices = false)
{
  vtkNew<vtkETFVolumeReader> reader;
  reader->SetFileName(name.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const std::string what = name + " (" + format + ")";
  etf_test::Check(std::string(reader->GetFormatName()) == format, what + ": format name");
  if (!etf_test::Check(dims[0] == Dims[0] && dims[1] == Dims[1] && dims[2] == Dims[2],
        what + ": dimensions", dims[0] * 10000 + dims[1] * 100 + dims[2]))
  {
    return;
  }
  double spacing[3];
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    etf_test::Check(
      std::abs(spacing[a] - Spacing[a]) < 1e-5, what + ": spacing", spacing[a], Spacing[a]);
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int wrong = 0;
  for (int z = 0; z < Dims[2]; ++z)
    for (int y = 0; y < Dims[1]; ++y)
      for (int x = 0; x < Dims[0]; ++x)
        wrong += scalars->GetComponent(x + Dims[0] * (y + Dims[1] * z), 0) !=
          Value(x, y, reversedSlices ? Dims[2] - 1 - z : z);
  etf_test::Check(wrong == 0, what + ": voxels differing from the written ones", wrong);
}

void CheckFails(const std::string& name, const char* expectedText)
{
  vtkNew<vtkETFVolumeReader> reader;
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(reader);
  reader->SetFileName(name.c_str());
  reader->Update();
  etf_test::Check(messages->GetErrors() == 1, name + ": one error", messages->GetErrors());
  etf_test::Check(messages->LastContains(expectedText),
    name + ": the error says '" + expectedText + "': " + messages->GetLast());
  etf_test::Check(reader->GetOutput()->GetNumberOfPoints() == 0, name + ": empty output");
  etf_test::Check(std::string(reader->GetFormatName()).empty(), name + ": no format name");
  // Updating again without a change re-reports nothing and still yields nothing.
  reader->Update();
  etf_test::Check(messages->GetErrors() == 1, name + ": no second error", messages->GetErrors());
}
} // namespace

int main(int argc, char* argv[])
{
  std::string temporary = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
      temporary = argv[i + 1];
  }
  const std::string dir = temporary + "/volume-reader";
  vtksys::SystemTools::RemoveADirectory(dir);
  vtksys::SystemTools::MakeDirectory(dir + "/dicom");
  auto volume = MakeVolume();
  const std::vector<unsigned short> voxels = RawVoxels();
  const std::size_t bytes = voxels.size() * sizeof(unsigned short);

  WriteBytes(dir + "/v.raw", "", voxels.data(), bytes);
  WriteBytes(dir + "/v.nhdr", NrrdHeader("v.raw"));
  WriteBytes(dir + "/v.nrrd", NrrdHeader("") + "\n", voxels.data(), bytes);
  {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetInputData(volume);
    w->SetFileName((dir + "/v.vti").c_str());
    w->Write();
  }
  for (const char* name : { "/v.mha", "/v.mhd" })
  {
    vtkNew<vtkMetaImageWriter> w;
    w->SetInputData(volume);
    w->SetFileName((dir + name).c_str());
    w->SetCompression(false);
    w->Write();
  }
  for (const char* name : { "/v.nii", "/v.nii.gz" })
  {
    vtkNew<vtkNIFTIImageWriter> w;
    w->SetInputData(volume);
    w->SetFileName((dir + name).c_str());
    w->Write();
  }
  {
    vtkNew<vtkStructuredPointsWriter> w;
    w->SetInputData(volume);
    w->SetFileName((dir + "/v.vtk").c_str());
    w->SetFileTypeToBinary();
    w->Write();
  }
  for (int z = 0; z < Dims[2]; ++z)
  {
    WriteDicomSlice(dir + "/dicom/slice" + std::to_string(z) + ".dcm", z, voxels);
  }

  CheckRead(dir + "/v.nhdr", "NRRD");
  CheckRead(dir + "/v.nrrd", "NRRD");
  CheckRead(dir + "/v.vti", "VTI");
  CheckRead(dir + "/v.mha", "MetaImage");
  CheckRead(dir + "/v.mhd", "MetaImage");
  CheckRead(dir + "/v.nii", "NIfTI");
  CheckRead(dir + "/v.nii.gz", "NIfTI");
  CheckRead(dir + "/v.vtk", "legacy VTK");
  CheckRead(dir + "/dicom", "DICOM", /*reversedSlices=*/true);
  {
    // One slice alone: a 12 x 6 x 1 image whose voxels are slice 0's.
    vtkNew<vtkETFVolumeReader> reader;
    reader->SetFileName((dir + "/dicom/slice0.dcm").c_str());
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    etf_test::Check(dims[0] == 12 && dims[1] == 6 && dims[2] == 1, "one DICOM slice: 12 x 6 x 1");
    double range[2] = { -1, -1 };
    if (reader->GetOutput()->GetPointData()->GetScalars())
      reader->GetOutput()->GetPointData()->GetScalars()->GetRange(range);
    etf_test::Check(range[0] == 0 && range[1] == Value(11, 5, 0), "one DICOM slice: its values",
      range[1]);
  }
  // Upper-case extensions are the same formats.
  vtksys::SystemTools::CopyFileAlways(dir + "/v.vti", dir + "/UPPER.VTI");
  CheckRead(dir + "/UPPER.VTI", "VTI");

  // Failures: each one error from the reader, naming the reason.
  WriteBytes(dir + "/unknown.xyz", "not a volume");
  CheckFails(dir + "/unknown.xyz", "unknown volume format");
  CheckFails(dir + "/unknown.xyz",
    (std::string("(known: ") + vtkETFVolumeReader::GetSupportedExtensions() + ")").c_str());

  // The one list of extensions: each selects a format, in any case; every
  // format read above is on it, and nothing else is.
  {
    std::istringstream words(vtkETFVolumeReader::GetSupportedExtensions());
    std::string word;
    std::vector<std::string> listed;
    while (words >> word && word[0] == '.')
    {
      listed.push_back(word);
      etf_test::Check(vtkETFVolumeReader::FormatForFileName(("v" + word).c_str()) != nullptr,
        "a format for the listed " + word);
      const std::string upper = vtksys::SystemTools::UpperCase("v" + word);
      etf_test::Check(vtkETFVolumeReader::FormatForFileName(upper.c_str()) != nullptr &&
          std::string(vtkETFVolumeReader::FormatForFileName(upper.c_str())) ==
            vtkETFVolumeReader::FormatForFileName(("v" + word).c_str()),
        "the same format for " + upper);
    }
    etf_test::Check(word == "or", "the list ends in 'or a DICOM folder'");
    const std::vector<std::string> expected = { ".nrrd", ".nhdr", ".vti", ".mha", ".mhd", ".nii",
      ".nii.gz", ".hdr", ".img", ".dcm", ".vtk" };
    etf_test::Check(listed == expected, "the listed extensions", double(listed.size()),
      double(expected.size()));
    etf_test::Check(vtkETFVolumeReader::FormatForFileName("v.nii.gzip") == nullptr,
      "an extension not listed selects no format");
  }
  CheckFails(dir + "/missing.nhdr", "no such file");
  // (A header with an unknown type gets a vtkGenericWarningMacro from inside
  // vtkNrrdReader, which no observer can catch: not tested here.)
  WriteBytes(dir + "/broken.nhdr", NrrdHeader("absent.raw"));
  CheckFails(dir + "/broken.nhdr", "as NRRD");
  // (Nor a truncated raw file: vtkImageReader's templated read warns with
  // vtkGenericWarningMacro and returns the voxels it has.)
  WriteBytes(dir + "/broken.vti", "<VTKFile type=\"ImageData\"> truncated");
  CheckFails(dir + "/broken.vti", "as VTI");
  WriteBytes(dir + "/broken.mha", "garbage\x01\x02 that is no MetaImage header");
  CheckFails(dir + "/broken.mha", "as MetaImage");
  WriteBytes(dir + "/broken.nii", std::string(100, 'x'));
  CheckFails(dir + "/broken.nii", "as NIfTI");
  WriteBytes(dir + "/polydata.vtk",
    "# vtk DataFile Version 3.0\npoints\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\n");
  CheckFails(dir + "/polydata.vtk", "as legacy VTK");
  vtksys::SystemTools::MakeDirectory(dir + "/empty-folder");
  CheckFails(dir + "/empty-folder", "as DICOM");
  return ETF_TEST_RESULT();
}
