#include "vtkETFJSONWriter.h"

#include "vtkETFFeatureSpace.h"
#include "vtkETFJSONFormat.h"
#include "vtkETFSetState.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"

#include "vtk_jsoncpp.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

vtkStandardNewMacro(vtkETFJSONWriter);

namespace
{
Json::Value NumberArray(const double* values, int n)
{
  Json::Value array(Json::arrayValue);
  for (int i = 0; i < n; ++i)
  {
    array.append(values[i]);
  }
  return array;
}

Json::Value FeatureSpaceValue(vtkETFFeatureSpace* space)
{
  Json::Value object(Json::objectValue);
  object["mode"] = space->GetModeAsString();
  Json::Value axes(Json::arrayValue);
  for (int a = 0; a < 2; ++a)
  {
    Json::Value axis(Json::objectValue);
    axis["arrayName"] = space->GetArrayName(a);
    axis["component"] = space->GetArrayComponent(a);
    // Only an explicit label: a derived one follows the arrays when read back.
    axis["label"] = space->GetExplicitAxisLabel(a);
    axes.append(axis);
  }
  object["axes"] = axes;
  return object;
}

std::string ErrnoText(const std::string& what, int error)
{
  return what + ": " + std::strerror(error);
}

/// Removes the temporary file unless the write got as far as the rename.
struct TemporaryFile
{
  std::string Path;
  int Descriptor = -1;
  bool Renamed = false;
  ~TemporaryFile()
  {
    if (this->Descriptor >= 0)
    {
      ::close(this->Descriptor);
    }
    if (!this->Renamed && !this->Path.empty())
    {
      ::unlink(this->Path.c_str());
    }
  }
};

/// Writes text to target through a temporary file beside it, renamed over
/// target only after a complete, checked, fsync'ed write. Returns "" or why
/// it failed; target is untouched on failure.
std::string WriteAtomically(const std::string& requested, const std::string& text)
{
  // Replace the file a symbolic link points at, not the link.
  std::string target = requested;
  struct stat status;
  if (::lstat(target.c_str(), &status) == 0 && S_ISLNK(status.st_mode))
  {
    if (char* resolved = ::realpath(target.c_str(), nullptr))
    {
      target = resolved;
      std::free(resolved);
    }
  }
  const bool exists = ::stat(target.c_str(), &status) == 0;
  if (exists && !S_ISREG(status.st_mode))
  {
    return target + " exists and is not a regular file";
  }
  const std::size_t slash = target.rfind('/');
  const std::string directory = slash == std::string::npos ? "." : target.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);

  static std::atomic<unsigned> counter{ 0 };
  TemporaryFile temporary;
  for (int attempt = 0; attempt < 100 && temporary.Descriptor < 0; ++attempt)
  {
    temporary.Path = directory + (slash == std::string::npos ? "/." : ".") + base + ".tmp-" +
      std::to_string(::getpid()) + "-" + std::to_string(counter++);
    // O_EXCL: never reuse (or follow a link planted at) an existing name.
    temporary.Descriptor =
      ::open(temporary.Path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (temporary.Descriptor < 0 && errno != EEXIST)
    {
      const int error = errno;
      temporary.Path.clear();
      return ErrnoText("cannot create a temporary file in " + directory, error);
    }
  }
  if (temporary.Descriptor < 0)
  {
    temporary.Path.clear();
    return "cannot find an unused temporary file name in " + directory;
  }
  if (exists && ::fchmod(temporary.Descriptor, status.st_mode & 07777) != 0)
  {
    return ErrnoText("cannot give " + temporary.Path + " the permissions of " + target, errno);
  }
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0)
  {
    const ssize_t written = ::write(temporary.Descriptor, data, left);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      // written == 0 cannot happen for a regular file; count it as a failure.
      return ErrnoText("cannot write " + temporary.Path, written < 0 ? errno : EIO);
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  if (::fsync(temporary.Descriptor) != 0)
  {
    return ErrnoText("cannot flush " + temporary.Path, errno);
  }
  const int descriptor = temporary.Descriptor;
  temporary.Descriptor = -1;
  if (::close(descriptor) != 0)
  {
    return ErrnoText("cannot close " + temporary.Path, errno);
  }
  if (::rename(temporary.Path.c_str(), target.c_str()) != 0)
  {
    return ErrnoText("cannot rename " + temporary.Path + " to " + target, errno);
  }
  temporary.Renamed = true;
  // Make the rename itself durable; the file is complete either way.
  const int directoryDescriptor = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directoryDescriptor >= 0)
  {
    ::fsync(directoryDescriptor);
    ::close(directoryDescriptor);
  }
  return std::string();
}
} // namespace

//------------------------------------------------------------------------------
vtkETFJSONWriter::vtkETFJSONWriter() = default;

vtkETFJSONWriter::~vtkETFJSONWriter()
{
  this->SetFileName(nullptr);
}

int vtkETFJSONWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkEllipsoidalGaussianTransferFunction");
  return 1;
}

std::string vtkETFJSONWriter::ToString(vtkEllipsoidalGaussianTransferFunction* set)
{
  if (!set)
  {
    return std::string();
  }
  const auto state = set->GetState();
  Json::Value root(Json::objectValue);
  root["format"] = vtketf_json::FormatName;
  root["version"] = vtketf_json::CurrentVersion;
  root["featureSpace"] = FeatureSpaceValue(state->FeatureSpace);
  Json::Value functions(Json::arrayValue);
  for (const vtkETFFunctionState& f : state->Functions)
  {
    Json::Value item(Json::objectValue);
    item["center"] = NumberArray(f.Center, 2);
    item["covariance"] = NumberArray(f.Covariance, 3);
    item["peakOpacity"] = f.PeakOpacity;
    item["color"] = NumberArray(f.Color, 3);
    item["visible"] = f.Visible;
    item["locked"] = f.Locked;
    item["weight"] = f.Weight;
    functions.append(item);
  }
  root["functions"] = functions;

  Json::StreamWriterBuilder builder;
  // 17 significant digits: every double reads back bit-identical.
  builder["precision"] = 17;
  builder["precisionType"] = "significant";
  builder["indentation"] = "  ";
  // Labels as they are ("µ", not "\u00b5"); IsWritable made sure they are UTF-8.
  builder["emitUTF8"] = true;
  return Json::writeString(builder, root) + "\n";
}

std::string vtkETFJSONWriter::Check(vtkEllipsoidalGaussianTransferFunction* set)
{
  vtkETFFeatureSpace* space = set->GetFeatureSpace();
  for (int a = 0; a < 2; ++a)
  {
    if (!vtketf_json::IsValidText(space->GetArrayName(a)) ||
      !vtketf_json::IsValidText(space->GetExplicitAxisLabel(a)))
    {
      return "the array name or label of feature axis " + std::to_string(a) +
        " is not valid UTF-8 (JSON text must be)";
    }
  }
  return std::string();
}

void vtkETFJSONWriter::WriteData()
{
  auto* set = vtkEllipsoidalGaussianTransferFunction::SafeDownCast(this->GetInput());
  if (!set)
  {
    vtkErrorMacro(<< "the input is not a vtkEllipsoidalGaussianTransferFunction");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string invalid = Check(set);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< "not written: " << invalid);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string text = ToString(set);
  if (this->WriteToOutputString)
  {
    this->OutputString = text;
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no file name");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string error = WriteAtomically(this->FileName, text);
  if (!error.empty())
  {
    vtkErrorMacro(<< "not written (" << this->FileName << " is unchanged): " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

bool vtkETFJSONWriter::WriteSet(vtkEllipsoidalGaussianTransferFunction* set)
{
  if (!set)
  {
    vtkErrorMacro(<< "WriteSet: null set");
    return false;
  }
  this->SetInputData(set);
  return this->Write() == 1;
}

void vtkETFJSONWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "WriteToOutputString: " << (this->WriteToOutputString ? "On" : "Off") << "\n";
  os << indent << "OutputString: " << this->OutputString.size() << " bytes\n";
}
