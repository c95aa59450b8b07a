#include "vtkETFJSONReader.h"

#include "vtkETFFeatureSpace.h"
#include "vtkETFJSONFormat.h"
#include "vtkETFSetState.h"
#include "vtkErrorCode.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "vtk_jsoncpp.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkETFJSONReader);

namespace
{
/// A parse failure: the message names the defect.
struct Failure
{
  std::string Message;
};

[[noreturn]] void Fail(const std::string& message)
{
  throw Failure{ message };
}

/// The document, at most limit bytes; a longer one (or an endless stream) is
/// refused after reading limit + 1 bytes.
std::string ReadFile(const char* fileName, long long limit)
{
  if (!fileName || !*fileName)
  {
    Fail("no file name");
  }
  std::ifstream file(fileName, std::ios::binary);
  if (!file)
  {
    Fail(std::string("cannot open ") + fileName);
  }
  std::string text;
  std::vector<char> chunk(1 << 16);
  while (file && static_cast<long long>(text.size()) <= limit)
  {
    file.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(file.gcount()));
  }
  if (file.bad())
  {
    Fail(std::string("cannot read ") + fileName);
  }
  if (static_cast<long long>(text.size()) > limit)
  {
    Fail(std::string(fileName) + " is larger than " + std::to_string(limit) + " bytes");
  }
  return text;
}

/// Counts, without parsing, the JSON values (openings and commas) and the
/// objects that are elements of an array member of the root object (the
/// "functions" entries), so that an oversized document is refused before
/// jsoncpp builds a tree of it (1.8 s and ~1 GiB for 100,000 ETFs). Strings
/// are skipped with their escapes; malformed text is left to the parser.
void CheckCounts(const std::string& text)
{
  long long values = 1;
  int functions = 0;
  long long depth = 0;
  char kinds[2] = { 0, 0 }; // the containers at depths 0 and 1
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char ch = text[i];
    if (ch == '"')
    {
      for (++i; i < text.size() && text[i] != '"'; ++i)
      {
        i += text[i] == '\\' ? 1 : 0;
      }
      continue;
    }
    if (ch == '{' || ch == '[')
    {
      // depth < 0 after more closings than openings: malformed, the parser
      // reports it (the fuzzer found the out-of-bounds write without the guard).
      if (depth >= 0 && depth < 2)
      {
        kinds[depth] = ch;
      }
      if (ch == '{' && depth == 2 && kinds[0] == '{' && kinds[1] == '[' &&
        ++functions > vtkETFJSONReader::GetMaximumNumberOfFunctions())
      {
        Fail("more than " + std::to_string(vtkETFJSONReader::GetMaximumNumberOfFunctions()) +
          " ETFs");
      }
      ++depth;
    }
    else if (ch == '}' || ch == ']')
    {
      --depth;
    }
    if ((ch == '{' || ch == '[' || ch == ',') &&
      ++values > vtkETFJSONReader::GetMaximumNumberOfValues())
    {
      Fail("more than " + std::to_string(vtkETFJSONReader::GetMaximumNumberOfValues()) +
        " JSON values");
    }
  }
}

Json::Value ParseJSON(const std::string& text)
{
  Json::CharReaderBuilder builder;
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  builder.settings_["stackLimit"] = vtkETFJSONReader::GetMaximumNestingDepth();
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  bool parsed = false;
  try
  {
    parsed = reader->parse(text.data(), text.data() + text.size(), &root, &errors);
  }
  catch (const Json::Exception& e)
  {
    // jsoncpp throws (instead of reporting) when stackLimit is exceeded.
    const std::string what = e.what();
    Fail(what.find("stackLimit") != std::string::npos
        ? "nested deeper than " + std::to_string(vtkETFJSONReader::GetMaximumNestingDepth()) +
          " levels"
        : "invalid JSON: " + what);
  }
  if (!parsed)
  {
    Fail("invalid JSON: " + errors);
  }
  return root;
}

/// Reads one JSON document's values, with the text at hand for the checks
/// that jsoncpp's values cannot answer (did a number underflow?).
class DocumentReader
{
public:
  explicit DocumentReader(const std::string& text)
    : Text(text)
  {
  }

  double Number(const Json::Value& value, const std::string& what) const
  {
    if (!value.isNumeric() || value.isBool())
    {
      Fail(what + " must be a number");
    }
    const double number = value.asDouble();
    if (!std::isfinite(number))
    {
      Fail(what + " is not finite");
    }
    if (number == 0.0 && value.type() == Json::realValue && this->HasNonZeroDigit(value))
    {
      Fail(what + " underflows to 0 (smaller than the smallest double)");
    }
    return number;
  }

  void Numbers(const Json::Value& value, int n, double* out, const std::string& what) const
  {
    if (!value.isArray() || static_cast<int>(value.size()) != n)
    {
      Fail(what + " must be an array of " + std::to_string(n) + " numbers");
    }
    for (int i = 0; i < n; ++i)
    {
      out[i] = this->Number(value[i], what);
    }
  }

  static std::string String(const Json::Value& value, const std::string& what)
  {
    if (!value.isString())
    {
      Fail(what + " must be a string");
    }
    std::string text = value.asString();
    // The feature space keeps C strings: a U+0000 would silently cut the name.
    if (text.find('\0') != std::string::npos)
    {
      Fail(what + " must not contain U+0000");
    }
    if (!vtketf_json::IsValidText(text))
    {
      Fail(what + " is not valid UTF-8");
    }
    return text;
  }

  static int Integer(const Json::Value& value, const std::string& what)
  {
    // The type, not isInt(): jsoncpp's isInt() is true for 1.0.
    if ((value.type() != Json::intValue && value.type() != Json::uintValue) || !value.isInt())
    {
      Fail(what + " must be an integer");
    }
    return value.asInt();
  }

  static const Json::Value& Member(
    const Json::Value& object, const char* key, const std::string& where)
  {
    if (!object.isMember(key))
    {
      Fail(where + "missing field \"" + key + "\"");
    }
    return object[key];
  }

  vtkETFFunctionState Function(const Json::Value& object) const
  {
    if (!object.isObject())
    {
      Fail("must be an object");
    }
    vtkETFFunctionState f;
    this->Numbers(Member(object, "center", ""), 2, f.Center, "\"center\"");
    this->Numbers(Member(object, "covariance", ""), 3, f.Covariance, "\"covariance\"");
    this->Numbers(Member(object, "color", ""), 3, f.Color, "\"color\"");
    f.PeakOpacity = this->Number(Member(object, "peakOpacity", ""), "\"peakOpacity\"");
    if (object.isMember("weight"))
    {
      f.Weight = this->Number(object["weight"], "\"weight\"");
    }
    const Json::Value& visible = Member(object, "visible", "");
    if (!visible.isBool() || (object.isMember("locked") && !object["locked"].isBool()))
    {
      Fail("\"visible\" and \"locked\" must be booleans");
    }
    f.Visible = visible.asBool();
    f.Locked = object.get("locked", false).asBool();
    std::string error;
    if (!f.IsValid(&error))
    {
      Fail(error);
    }
    return f;
  }

  /// Version 2's "featureSpace".
  static void FeatureSpace(const Json::Value& object, vtkETFFeatureSpace* space)
  {
    if (!object.isObject())
    {
      Fail("\"featureSpace\" must be an object");
    }
    const int mode = vtkETFFeatureSpace::GetModeFromString(
      String(Member(object, "mode", "featureSpace: "), "\"featureSpace.mode\"").c_str());
    if (mode < 0)
    {
      Fail("unknown \"featureSpace.mode\" (ValueGradientMagnitude or TwoFields)");
    }
    space->SetMode(mode);
    const Json::Value& axes = Member(object, "axes", "featureSpace: ");
    if (!axes.isArray() || axes.size() != 2)
    {
      Fail("\"featureSpace.axes\" must be an array of exactly 2 objects");
    }
    for (int a = 0; a < 2; ++a)
    {
      const Json::Value& axis = axes[a];
      const std::string where = "featureSpace.axes[" + std::to_string(a) + "]";
      if (!axis.isObject())
      {
        Fail("\"" + where + "\" must be an object");
      }
      space->SetArrayName(a, String(Member(axis, "arrayName", where + ": "), where).c_str());
      const int component = Integer(Member(axis, "component", where + ": "), where + ".component");
      if (component < -1)
      {
        Fail(where + ".component must be at least -1");
      }
      space->SetArrayComponent(a, component);
      if (axis.isMember("label"))
      {
        space->SetAxisLabel(a, String(axis["label"], where + ".label").c_str());
      }
    }
  }

  /// Version 1's optional "featureNames" become the axis labels.
  static void FeatureNames(const Json::Value& names, vtkETFFeatureSpace* space)
  {
    if (!names.isArray() || names.size() != 2)
    {
      Fail("\"featureNames\" must be an array of exactly 2 strings");
    }
    for (int a = 0; a < 2; ++a)
    {
      space->SetAxisLabel(a, String(names[a], "\"featureNames\"").c_str());
    }
  }

  std::shared_ptr<vtkETFSetState> Document(const Json::Value& root) const
  {
    if (!root.isObject() || !root["format"].isString() ||
      root["format"].asString() != vtketf_json::FormatName)
    {
      Fail(std::string("not a \"") + vtketf_json::FormatName + "\" document");
    }
    const int version = root.isMember("version") ? Integer(root["version"], "\"version\"") : 0;
    if (version != 1 && version != 2)
    {
      Fail("unsupported version (this reader knows versions 1 and 2)");
    }
    auto state = std::make_shared<vtkETFSetState>();
    state->FeatureSpace = vtkSmartPointer<vtkETFFeatureSpace>::New();
    if (version == 1 && root.isMember("featureNames"))
    {
      FeatureNames(root["featureNames"], state->FeatureSpace);
    }
    if (version == 2)
    {
      if (root.isMember("featureNames"))
      {
        Fail("\"featureNames\" is version 1; version 2 has featureSpace.axes[].label");
      }
      FeatureSpace(Member(root, "featureSpace", ""), state->FeatureSpace);
    }
    const Json::Value& functions = root["functions"];
    if (!functions.isArray())
    {
      Fail("\"functions\" must be an array");
    }
    if (functions.size() > static_cast<Json::ArrayIndex>(vtkETFJSONReader::GetMaximumNumberOfFunctions()))
    {
      Fail("more than " + std::to_string(vtkETFJSONReader::GetMaximumNumberOfFunctions()) + " ETFs");
    }
    for (Json::ArrayIndex j = 0; j < functions.size(); ++j)
    {
      try
      {
        state->Functions.push_back(this->Function(functions[j]));
      }
      catch (const Failure& f)
      {
        Fail("function " + std::to_string(j) + ": " + f.Message);
      }
    }
    return state;
  }

private:
  /// Whether a number's digits before its exponent include a non-zero one
  /// (jsoncpp keeps each value's offsets in the text).
  bool HasNonZeroDigit(const Json::Value& value) const
  {
    const auto begin = static_cast<std::size_t>(value.getOffsetStart());
    const auto end = std::min(static_cast<std::size_t>(value.getOffsetLimit()), this->Text.size());
    for (std::size_t i = begin; i < end && this->Text[i] != 'e' && this->Text[i] != 'E'; ++i)
    {
      if (this->Text[i] >= '1' && this->Text[i] <= '9')
      {
        return true;
      }
    }
    return false;
  }

  const std::string& Text;
};
} // namespace

//------------------------------------------------------------------------------
struct vtkETFJSONReader::Internals
{
  std::string InputString;
  std::string LastError;

  /// The document as a set state, or null with LastError set.
  std::shared_ptr<vtkETFSetState> Read(vtkETFJSONReader* self)
  {
    this->LastError.clear();
    try
    {
      const long long limit = vtkETFJSONReader::GetMaximumDocumentSize();
      std::string fromFile;
      if (!self->ReadFromInputString)
      {
        fromFile = ReadFile(self->FileName, limit);
      }
      else if (static_cast<long long>(this->InputString.size()) > limit)
      {
        Fail("the input string is larger than " + std::to_string(limit) + " bytes");
      }
      const std::string& text = self->ReadFromInputString ? this->InputString : fromFile;
      CheckCounts(text);
      return DocumentReader(text).Document(ParseJSON(text));
    }
    catch (const Failure& f)
    {
      this->LastError = f.Message;
    }
    catch (const std::bad_alloc&)
    {
      this->LastError = "out of memory";
    }
    catch (const std::exception& e)
    {
      // Whatever else jsoncpp may throw (Json::LogicError from an accessor).
      this->LastError = std::string("unexpected error: ") + e.what();
    }
    return nullptr;
  }

  std::string Source(vtkETFJSONReader* self) const
  {
    return self->ReadFromInputString ? std::string("input string")
                                     : std::string(self->FileName ? self->FileName : "(no file)");
  }
};

vtkETFJSONReader::vtkETFJSONReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkETFJSONReader::~vtkETFJSONReader()
{
  this->SetFileName(nullptr);
}

void vtkETFJSONReader::SetInputString(const std::string& text)
{
  if (this->Impl->InputString != text)
  {
    this->Impl->InputString = text;
    this->Modified();
  }
}

std::string vtkETFJSONReader::GetInputString()
{
  return this->Impl->InputString;
}

const char* vtkETFJSONReader::GetLastError()
{
  return this->Impl->LastError.c_str();
}

vtkEllipsoidalGaussianTransferFunction* vtkETFJSONReader::GetOutput()
{
  return vtkEllipsoidalGaussianTransferFunction::SafeDownCast(this->GetOutputDataObject(0));
}

//------------------------------------------------------------------------------
bool vtkETFJSONReader::ReadInto(vtkEllipsoidalGaussianTransferFunction* target)
{
  if (!target)
  {
    this->Impl->LastError = "null target";
    vtkErrorMacro(<< "ReadInto: null target");
    return false;
  }
  const std::shared_ptr<vtkETFSetState> state = this->Impl->Read(this);
  // SetState validates every ETF again, so a reader bug cannot store a bad one.
  if (!state || !target->SetState(*state, "Read JSON", &this->Impl->LastError))
  {
    vtkErrorMacro(<< "ReadInto: " << this->Impl->Source(this) << ": " << this->Impl->LastError);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkETFJSONReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkEllipsoidalGaussianTransferFunction");
  return 1;
}

vtkTypeBool vtkETFJSONReader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  vtkInformation* outInfo = outputs->GetInformationObject(0);
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    // vtkDataObjectTypes cannot make this type: make it here, once.
    if (!vtkEllipsoidalGaussianTransferFunction::GetData(outInfo))
    {
      vtkNew<vtkEllipsoidalGaussianTransferFunction> output;
      outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
    }
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    vtkEllipsoidalGaussianTransferFunction* output =
      vtkEllipsoidalGaussianTransferFunction::GetData(outInfo);
    if (!output)
    {
      vtkErrorMacro(<< "no output set");
      return 0;
    }
    this->SetErrorCode(vtkErrorCode::NoError);
    const std::shared_ptr<vtkETFSetState> state = this->Impl->Read(this);
    if (!state || !output->SetState(*state, "Read JSON", &this->Impl->LastError))
    {
      // Reported once, here; returning 0 would add the executive's own error.
      // The output stays empty (the pipeline initialized it).
      vtkErrorMacro(<< this->Impl->Source(this) << ": " << this->Impl->LastError);
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      return 1;
    }
    // A freshly read output has nothing to undo.
    output->ClearHistory();
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}

void vtkETFJSONReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFromInputString: " << (this->ReadFromInputString ? "On" : "Off") << "\n";
  os << indent << "InputString: " << this->Impl->InputString.size() << " bytes\n";
  os << indent << "LastError: " << this->Impl->LastError << "\n";
}
