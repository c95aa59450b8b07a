// vtkETFJSONReader / vtkETFJSONWriter: bit-exact round trip (ETFs and feature
// space), ReadInto as one undo step, the reader as a pipeline source, a
// hand-written version-1 document and the shipped version-1 files, malformed
// documents (each rejected with one error, set, history and MTime untouched)
// and the limits (size, ETF count, values, nesting depth, /dev/zero).
#include "vtkETFEditHistory.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFJSONReader.h"
#include "vtkETFJSONWriter.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "etfTestArguments.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkNew.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace
{
using ETF = vtkEllipsoidalGaussianTransferFunction;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// ETFs with values that need all 17 digits (thirds, tiny and huge magnitudes)
/// in a two-field feature space with labels that need escaping.
void FillAwkward(ETF* tf)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < 6; ++j)
  {
    const double magnitude = std::pow(10.0, 3 * j - 6); // 1e-6 .. 1e9
    const double center[2] = { magnitude * u(rng), 1.0 / 3.0 + u(rng) };
    const double a = magnitude * (1.0 + unit(rng)), b = a * (0.1 + 0.8 * unit(rng));
    const double rgb[3] = { unit(rng), unit(rng), unit(rng) };
    tf->AddFunctionFromRadii(center, a, b, 180.0 * u(rng), unit(rng), rgb);
  }
  tf->SetVisibility(2, false);
  tf->SetLocked(3, true);
  const double mean[2] = { 0.1, 0.2 };
  const double cov[3] = { 0.3, 0.1, 0.7 };
  tf->AddFunctionFromComponent(0.123456789012345678, mean, cov);
  // A subnormal entry must survive too (1e-310 is no underflow).
  const double subnormal[2] = { 1e-310, -4.9e-324 };
  const double white[3] = { 1.0, 1.0, 1.0 };
  tf->AddFunction(subnormal, cov, 0.5, white);
  vtkNew<vtkETFFeatureSpace> space;
  space->SetModeToTwoFields();
  space->SetArrayName(0, "velocity \"u\"");
  space->SetArrayComponent(0, -1);
  space->SetArrayName(1, "MRA");
  space->SetArrayComponent(1, 2);
  space->SetAxisLabel(0, "scalar value");
  space->SetAxisLabel(1, "gradient \"magnitude\" \xc2\xb5");
  tf->SetFeatureSpace(space);
}

std::string Write(ETF* tf)
{
  return vtkETFJSONWriter::ToString(tf);
}

bool ReadString(ETF* target, const std::string& text, vtkETFJSONReader* reader = nullptr)
{
  vtkNew<vtkETFJSONReader> own;
  vtkETFJSONReader* r = reader ? reader : own.GetPointer();
  r->SetInputString(text);
  r->ReadFromInputStringOn();
  return r->ReadInto(target);
}

void TestRoundTrip(const std::string& tempDir)
{
  vtkNew<ETF> source;
  FillAwkward(source);
  const std::string text = Write(source);
  vtkNew<ETF> copy;
  ETF_CHECK(ReadString(copy, text));
  // Bit-exact ETFs, the same text again, the whole feature space.
  ETF_CHECK(BitwiseEqual(Snapshot(source), Snapshot(copy)));
  ETF_CHECK(Write(copy) == text);
  ETF_CHECK(copy->GetFeatureSpace()->IsEqual(source->GetFeatureSpace()));
  ETF_CHECK(std::string(copy->GetFeatureSpace()->GetExplicitAxisLabel(1)) ==
    source->GetFeatureSpace()->GetExplicitAxisLabel(1));
  // ReadInto is one undo step, and its undo restores ETFs and feature space.
  ETF_CHECK(copy->GetNumberOfUndoSteps() == 1);
  ETF_CHECK(std::string(copy->GetEditHistory()->GetUndoLabel()) == "Read JSON");
  ETF_CHECK(copy->Undo() && copy->GetNumberOfFunctions() == 0);
  ETF_CHECK(copy->GetFeatureSpace()->GetMode() == vtkETFFeatureSpace::VALUE_GRADIENT_MAGNITUDE);
  // Reading a document equal to the set changes nothing.
  ETF_CHECK(copy->Redo());
  const vtkMTimeType mtime = copy->GetMTime();
  ETF_CHECK(ReadString(copy, text) && copy->GetMTime() == mtime);
  ETF_CHECK(copy->GetNumberOfUndoSteps() == 1);

  const std::string fileName = tempDir + "/TestETFJSON.json";
  vtkNew<vtkETFJSONWriter> writer;
  writer->SetFileName(fileName.c_str());
  ETF_CHECK(writer->WriteSet(source));
  vtkNew<ETF> loaded;
  const double center[2] = { 0.0, 0.0 };
  const double rgb[3] = { 1.0, 1.0, 1.0 };
  loaded->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.5, rgb);
  const std::vector<double> beforeLoad = Snapshot(loaded);
  vtkNew<vtkETFJSONReader> reader;
  reader->SetFileName(fileName.c_str());
  ETF_CHECK(reader->ReadInto(loaded));
  ETF_CHECK(BitwiseEqual(Snapshot(source), Snapshot(loaded)));
  ETF_CHECK(loaded->Undo() && BitwiseEqual(Snapshot(loaded), beforeLoad));
  ETF_CHECK(loaded->Redo() && BitwiseEqual(Snapshot(loaded), Snapshot(source)));

  // The reader as a pipeline source: its output is the set, with no history.
  reader->Update();
  ETF* output = reader->GetOutput();
  ETF_CHECK(output && BitwiseEqual(Snapshot(output), Snapshot(source)));
  ETF_CHECK(output && output->GetFeatureSpace()->IsEqual(source->GetFeatureSpace()));
  ETF_CHECK(output && !output->CanUndo());
  // The writer to a string gives the same document as the file.
  writer->WriteToOutputStringOn();
  ETF_CHECK(writer->Write() == 1 && writer->GetOutputString() == text);
  std::ifstream file(fileName, std::ios::binary);
  const std::string onDisk((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ETF_CHECK(onDisk == text);
  std::remove(fileName.c_str());
  std::cout << "round trip: " << source->GetNumberOfFunctions() << " ETFs, " << text.size()
            << " characters\n";
}

void TestHandWrittenDocument()
{
  // The version-1 example of Documentation/etf-json-schema.md, minus optional fields.
  const std::string text = R"({
    "format": "vtketf-transfer-function",
    "version": 1,
    "functions": [
      { "center": [0.25, 10], "covariance": [0.01, -0.002, 4],
        "peakOpacity": 0.5, "color": [1, 0.5, 0], "visible": true },
      { "center": [-1e3, 2.5e-3], "covariance": [2, 0, 3], "peakOpacity": 1,
        "color": [0, 0, 1], "visible": false, "locked": true, "weight": 0.75 }
    ]
  })";
  vtkNew<ETF> tf;
  ETF_CHECK(ReadString(tf, text));
  if (tf->GetNumberOfFunctions() != 2)
  {
    ETF_CHECK(tf->GetNumberOfFunctions() == 2);
    return;
  }
  double c[2], s[3], rgb[3];
  tf->GetCenter(0, c);
  tf->GetCovariance(0, s);
  tf->GetColor(0, rgb);
  ETF_CHECK(c[0] == 0.25 && c[1] == 10.0);
  ETF_CHECK(s[0] == 0.01 && s[1] == -0.002 && s[2] == 4.0);
  ETF_CHECK(rgb[0] == 1.0 && rgb[1] == 0.5 && rgb[2] == 0.0);
  ETF_CHECK(tf->GetPeakOpacity(0) == 0.5 && tf->GetVisibility(0));
  // Defaults: locked false, weight 1.
  ETF_CHECK(!tf->GetLocked(0) && tf->GetWeight(0) == 1.0);
  tf->GetCenter(1, c);
  ETF_CHECK(c[0] == -1000.0 && c[1] == 0.0025);
  ETF_CHECK(!tf->GetVisibility(1) && tf->GetLocked(1) && tf->GetWeight(1) == 0.75);
  // No feature names: no labels, the default feature space.
  ETF_CHECK(std::string(tf->GetFeatureSpace()->GetExplicitAxisLabel(0)).empty());
  ETF_CHECK(tf->GetFeatureSpace()->GetMode() == vtkETFFeatureSpace::VALUE_GRADIENT_MAGNITUDE);

  // Version 1's featureNames become the axis labels.
  std::string named = text;
  named.insert(named.find("\"functions\""), R"("featureNames": ["density", "|grad|"], )");
  ETF_CHECK(ReadString(tf, named));
  ETF_CHECK(std::string(tf->GetFeatureSpace()->GetExplicitAxisLabel(0)) == "density");
  ETF_CHECK(std::string(tf->GetFeatureSpace()->GetExplicitAxisLabel(1)) == "|grad|");
  // "0.0e-999" is zero, not an underflow.
  ETF_CHECK(ReadString(tf,
    R"({"format": "vtketf-transfer-function", "version": 1, "functions": [{"center": [0.0e-999, -0E5], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true}]})"));
}

/// The shipped files are version 1 and must keep loading (they are not rewritten).
void TestShippedVersion1Files(const std::string& dataDir)
{
  for (const char* name : { "engine_etfs.json", "tooth_etfs.json" })
  {
    const std::string path = dataDir + "/../Rendering/Volume/Testing/Data/" + name;
    std::ifstream file(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    std::size_t centers = 0;
    for (std::size_t at = text.find("\"center\""); at != std::string::npos;
         at = text.find("\"center\"", at + 1))
    {
      ++centers;
    }
    ETF_CHECK(text.find("\"version\"") != std::string::npos && centers > 0);
    vtkNew<ETF> tf;
    vtkNew<vtkETFJSONReader> reader;
    reader->SetFileName(path.c_str());
    ETF_CHECK(reader->ReadInto(tf));
    ETF_CHECK(tf->GetNumberOfFunctions() == static_cast<int>(centers));
    ETF_CHECK(tf->GetFeatureSpace()->GetMode() == vtkETFFeatureSpace::VALUE_GRADIENT_MAGNITUDE);
    // Rewritten as version 2, read back bit-identical.
    vtkNew<ETF> again;
    const std::string version2 = Write(tf);
    ETF_CHECK(version2.find("\"version\" : 2") != std::string::npos);
    ETF_CHECK(ReadString(again, version2) && BitwiseEqual(Snapshot(tf), Snapshot(again)));
    std::cout << name << ": " << tf->GetNumberOfFunctions() << " ETFs (version 1)\n";
  }
}

const std::string V1 = R"("format": "vtketf-transfer-function", "version": 1)";
const std::string V2Object = R"({"mode": "ValueGradientMagnitude", "axes": [{"arrayName": "", "component": 0}, {"arrayName": "", "component": 1}]})";
const std::string V2Space = R"("featureSpace": )" + V2Object;
const std::string Good =
  R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})";

std::string Document(const std::string& functionBody, const std::string& header = V1)
{
  return "{" + header + R"(, "functions": [)" + functionBody + "]}";
}

std::string WithCenter(const std::string& center)
{
  return Document(R"({"center": )" + center +
    R"(, "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})");
}

std::string V2(const std::string& space)
{
  return R"("format": "vtketf-transfer-function", "version": 2, "featureSpace": )" + space;
}

std::string Nested(int depth)
{
  return Document(Good, V1 + R"(, "x": )" + std::string(depth, '[') + std::string(depth, ']'));
}

/// count compact ETFs.
std::string ManyFunctions(int count)
{
  std::string body;
  body.reserve(static_cast<std::size_t>(count) * (Good.size() + 1));
  for (int i = 0; i < count; ++i)
  {
    body += (i ? "," : "") + Good;
  }
  return Document(body);
}

struct Case
{
  std::string Name;
  std::string Text;
};

/// Every case must be rejected with one error and leave tf as it was.
void ExpectRejected(
  ETF* tf, const std::vector<Case>& cases, const char* group, bool timed = false)
{
  vtkNew<vtkETFJSONReader> reader;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(reader);
  const std::vector<double> reference = Snapshot(tf);
  const vtkMTimeType mtime = tf->GetMTime();
  const int undoSteps = tf->GetNumberOfUndoSteps();
  vtkNew<vtkETFFeatureSpace> space;
  space->DeepCopy(tf->GetFeatureSpace());
  for (const Case& c : cases)
  {
    const int failures = etf_test::FailureCount();
    const int before = errors->GetErrors();
    const Clock::time_point start = Clock::now();
    ETF_CHECK(!ReadString(tf, c.Text, reader));
    const double seconds = Seconds(start);
    ETF_CHECK(errors->GetErrors() == before + 1);
    ETF_CHECK(BitwiseEqual(Snapshot(tf), reference));
    ETF_CHECK(tf->GetFeatureSpace()->IsEqual(space));
    ETF_CHECK(tf->GetMTime() == mtime && tf->GetNumberOfUndoSteps() == undoSteps);
    if (etf_test::FailureCount() != failures)
    {
      std::cerr << "  in case: " << group << ": " << c.Name << "\n";
    }
    if (timed || seconds > 0.05)
    {
      std::cout << group << ": " << c.Name << " (" << c.Text.size() << " bytes) rejected in "
                << seconds << " s: " << reader->GetLastError() << "\n";
    }
  }
  std::cout << cases.size() << " " << group << " documents rejected; last: " << reader->GetLastError()
            << "\n";
}

void TestMalformed()
{
  // Sanity: the templates are valid, so each rejection below is due to its one defect.
  {
    vtkNew<ETF> tf;
    ETF_CHECK(ReadString(tf, Document(Good)) && tf->GetNumberOfFunctions() == 1);
    ETF_CHECK(ReadString(tf, Document(Good, V2(V2Object))) && tf->GetNumberOfFunctions() == 1);
    ETF_CHECK(ReadString(tf, Nested(40)));
  }
  const std::vector<Case> cases = {
    { "empty text", "" },
    { "not JSON", "this is not json" },
    { "truncated", Document(Good).substr(0, 60) },
    { "trailing garbage", Document(Good) + " x" },
    { "more closings than openings", "]]]}}{" + Document(Good) },
    { "root is an array", "[" + Good + "]" },
    { "missing format", "{\"version\": 1, \"functions\": []}" },
    { "wrong format", Document(Good, R"("format": "vtk-colormap", "version": 1)") },
    { "format not a string", Document(Good, R"("format": 3, "version": 1)") },
    { "missing version", Document(Good, R"("format": "vtketf-transfer-function")") },
    { "version 2 without featureSpace", Document(Good, R"("format": "vtketf-transfer-function", "version": 2)") },
    { "version 3", Document(Good, R"("format": "vtketf-transfer-function", "version": 3)") },
    { "version as string", Document(Good, R"("format": "vtketf-transfer-function", "version": "1")") },
    { "missing functions", "{" + V1 + "}" },
    { "functions an object", "{" + V1 + R"(, "functions": {}})" },
    { "function not an object", Document("[1, 2]") },
    { "missing center",
      Document(R"({"covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "missing covariance",
      Document(R"({"center": [0, 0], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "missing peakOpacity",
      Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "color": [1, 0, 0], "visible": true})") },
    { "missing color",
      Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "visible": true})") },
    { "missing visible",
      Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0]})") },
    { "center of 3", WithCenter("[0, 0, 0]") },
    { "center with a string", WithCenter(R"([0, "0"])") },
    { "center with a bool", WithCenter("[0, true]") },
    { "center infinite", WithCenter("[0, 1e999]") },
    { "NaN literal", WithCenter("[0, NaN]") },
    { "covariance not PD", Document(R"({"center": [0, 0], "covariance": [1, 2, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "covariance negative", Document(R"({"center": [0, 0], "covariance": [-1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "covariance zero", Document(R"({"center": [0, 0], "covariance": [0, 0, 0], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "covariance of 4", Document(R"({"center": [0, 0], "covariance": [1, 0, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "opacity above 1", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 1.5, "color": [1, 0, 0], "visible": true})") },
    { "opacity negative", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": -0.1, "color": [1, 0, 0], "visible": true})") },
    { "opacity a string", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": "0.5", "color": [1, 0, 0], "visible": true})") },
    { "color above 1", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 1.2, 0], "visible": true})") },
    { "color of 2", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0], "visible": true})") },
    { "visible a string", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": "yes"})") },
    { "locked a number", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true, "locked": 1})") },
    { "weight negative", Document(R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true, "weight": -1})") },
    { "duplicate key", Document(R"({"center": [0, 0], "center": [1, 1], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "featureNames not an array", Document(Good, V1 + R"(, "featureNames": "x")") },
    { "featureNames with a number", Document(Good, V1 + R"(, "featureNames": ["x", 2])") },
    { "second function bad", Document(Good + R"(, {"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": null})") },
  };
  vtkNew<ETF> tf;
  FillAwkward(tf);
  ExpectRejected(tf, cases, "malformed");
}

/// Issue 8 item 10 and the version-2 feature space: stricter than before.
void TestStrict()
{
  const std::string axis0 = R"({"arrayName": "", "component": 0})";
  auto space = [&](const std::string& axes, const std::string& mode = "ValueGradientMagnitude") {
    return Document(Good, V2(R"({"mode": ")" + mode + R"(", "axes": )" + axes + "}"));
  };
  const std::vector<Case> cases = {
    { "version 1.0", Document(Good, R"("format": "vtketf-transfer-function", "version": 1.0)") },
    { "version 2.0", Document(Good, R"("format": "vtketf-transfer-function", "version": 2.0, )" + V2Space) },
    { "featureNames of 1", Document(Good, V1 + R"(, "featureNames": ["a"])") },
    { "featureNames of 3", Document(Good, V1 + R"(, "featureNames": ["a", "b", "c"])") },
    { "center 1e-400", WithCenter("[1e-400, 0]") },
    { "center -2.5e-400", WithCenter("[0, -2.5e-400]") },
    { "center 1e400", WithCenter("[1e400, 0]") },
    { "covariance 1e-400",
      Document(R"({"center": [0, 0], "covariance": [1, 1e-400, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "thin beyond the condition limit",
      Document(R"({"center": [0, 0], "covariance": [5e7, 5e7, 5e7], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "axes of 1", space("[" + axis0 + "]") },
    { "axes of 3", space("[" + axis0 + "," + axis0 + "," + axis0 + "]") },
    { "axes not an array", space(axis0) },
    { "unknown mode", space("[" + axis0 + "," + axis0 + "]", "ValueValue") },
    { "mode a number", Document(Good, V2(R"({"mode": 1, "axes": [)" + axis0 + "," + axis0 + "]}")) },
    { "component 1.5", space("[" + axis0 + R"(, {"arrayName": "", "component": 1.5}])") },
    { "component -2", space("[" + axis0 + R"(, {"arrayName": "", "component": -2}])") },
    { "component a string", space("[" + axis0 + R"(, {"arrayName": "", "component": "1"}])") },
    { "arrayName a number", space("[" + axis0 + R"(, {"arrayName": 7, "component": 1}])") },
    { "missing arrayName", space("[" + axis0 + R"(, {"component": 1}])") },
    { "label with U+0000", space("[" + axis0 + R"(, {"arrayName": "", "component": 1, "label": "a\u0000b"}])") },
    { "label not UTF-8", space("[" + axis0 + R"(, {"arrayName": "", "component": 1, "label": "speed \xeb"}])") },
    { "label a lone surrogate", space("[" + axis0 + R"(, {"arrayName": "", "component": 1, "label": "\udc00"}])") },
    { "arrayName overlong UTF-8", space("[" + axis0 + R"(, {"arrayName": "\xc0\xaf", "component": 1}])") },
    { "featureNames not UTF-8", Document(Good, V1 + R"(, "featureNames": ["a", "\xff"])") },
    { "featureNames in version 2", Document(Good, V2(V2Object) + R"(, "featureNames": ["a", "b"])") },
    { "featureSpace not an object", Document(Good, V2("[]")) },
  };
  vtkNew<ETF> tf;
  FillAwkward(tf);
  ExpectRejected(tf, cases, "strict");
}

long MaximumResidentKiB()
{
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void TestLimits(const std::string& tempDir)
{
  // At the ETF limit: accepted (and timed).
  const int limit = vtkETFJSONReader::GetMaximumNumberOfFunctions();
  ETF_CHECK(limit == 4096 && vtkETFJSONReader::GetMaximumDocumentSize() == 16 << 20);
  {
    vtkNew<ETF> tf;
    const std::string text = ManyFunctions(limit);
    const Clock::time_point start = Clock::now();
    ETF_CHECK(ReadString(tf, text) && tf->GetNumberOfFunctions() == limit);
    std::cout << limit << " ETFs (" << text.size() << " bytes) read in " << Seconds(start)
              << " s; written by vtkETFJSONWriter: " << Write(tf).size() << " bytes\n";
  }
  std::string huge = ManyFunctions(100000); // the issue's 100,000 ETFs, compact: ~10 MB
  std::string written; // in the writer's layout: ~28 MB
  {
    vtkNew<ETF> one;
    ETF_CHECK(ReadString(one, Document(Good)));
    const std::string single = Write(one);
    // Keys are sorted: "functions" holds the last ']' ("version" follows it).
    const std::size_t first = single.find('{', single.find("\"functions\""));
    const std::size_t last = single.rfind('}', single.rfind(']'));
    const std::string item = single.substr(first, last + 1 - first);
    written = single.substr(0, first);
    for (int i = 0; i < 100000; ++i)
    {
      written += (i ? ",\n" : "") + item;
    }
    written += single.substr(last + 1);
  }
  std::string numbers = "[0";
  for (int i = 0; i < vtkETFJSONReader::GetMaximumNumberOfValues(); ++i)
  {
    numbers += ",0";
  }
  const std::string values = Document(Good, V1 + R"(, "x": )" + numbers + "]");
  const std::vector<Case> cases = {
    { "1000-deep nesting", Nested(1000) },
    { "100-deep nesting", Nested(100) },
    { "4097 ETFs", ManyFunctions(limit + 1) },
    { "100,000 compact ETFs", huge },
    { "100,000 ETFs as written", written },
    { "262,145 values", values },
    { "16 MiB + 1 of spaces", Document(Good) + std::string(16 << 20, ' ') },
  };
  vtkNew<ETF> tf;
  FillAwkward(tf);
  const Clock::time_point start = Clock::now();
  ExpectRejected(tf, cases, "over-limit", true);
  const double seconds = Seconds(start);
  std::cout << "over-limit documents (up to " << written.size() / 1e6 << " MB) rejected in "
            << seconds << " s in all\n";
  // The nesting limit is reported as such (jsoncpp's exception is caught, not
  // left to a generic handler or to abort the process as before).
  vtkNew<vtkETFJSONReader> deep;
  vtkNew<etf_test::MessageObserver> deepErrors;
  deepErrors->Observe(deep);
  ETF_CHECK(!ReadString(tf, Nested(1000), deep));
  ETF_CHECK(std::string(deep->GetLastError()) == "nested deeper than 64 levels");
  // The 100,000-ETF documents took 1.8 s to load before (19.7 s in the issue's
  // instrumented run); now a scan refuses them before any parsing.
  ETF_CHECK(seconds < 2.0);

}

/// Runs first, before the large documents raise the peak memory, so that the
/// growth measured for /dev/zero means something.
void TestFiles(const std::string& tempDir)
{
  vtkNew<ETF> tf;
  FillAwkward(tf);
  // Files: missing, a directory, no name, and an endless stream.
  vtkNew<vtkETFJSONReader> reader;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(reader);
  const std::vector<double> reference = Snapshot(tf);
  const vtkMTimeType mtime = tf->GetMTime();
  for (const std::string& name : { std::string("/nonexistent-directory/none.json"), tempDir,
         std::string(), std::string("/dev/zero") })
  {
    const int before = errors->GetErrors();
    const long memoryBefore = MaximumResidentKiB();
    const Clock::time_point t0 = Clock::now();
    reader->SetFileName(name.empty() ? nullptr : name.c_str());
    ETF_CHECK(!reader->ReadInto(tf));
    const double t = Seconds(t0);
    const long grown = MaximumResidentKiB() - memoryBefore;
    ETF_CHECK(errors->GetErrors() == before + 1);
    ETF_CHECK(BitwiseEqual(Snapshot(tf), reference) && tf->GetMTime() == mtime);
    // Bounded: 16 MiB read at most, then refused (it grew to 3.7 GB in 20 s
    // before). Memory is the real bound; the time limit only catches a read
    // that never stops, loose enough for a loaded machine (2 s flaked at a
    // load average of 12).
    ETF_CHECK(t < 30.0 && grown < 100 * 1024);
    std::cout << "file '" << name << "': " << reader->GetLastError() << " (" << t << " s, +"
              << grown / 1024 << " MiB)\n";
  }
  // The pipeline reports the same errors and leaves an empty output.
  reader->SetFileName("/dev/zero");
  reader->Update();
  ETF_CHECK(errors->GetErrors() == 5 && reader->GetOutput()->GetNumberOfFunctions() == 0);
  ETF_CHECK(reader->GetErrorCode() != 0);
  ETF_CHECK(!reader->ReadInto(nullptr) && errors->GetErrors() == 6);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string tempDir = etf_test::Argument(argc, argv, "-T", ".");
  TestFiles(tempDir);
  TestRoundTrip(tempDir);
  TestHandWrittenDocument();
  TestShippedVersion1Files(etf_test::Argument(argc, argv, "-D", "."));
  TestMalformed();
  TestStrict();
  TestLimits(tempDir);
  return ETF_TEST_RESULT();
}
