// JSON of vtkEllipsoidalGaussianTransferFunction: bit-exact round trip, files,
// a hand-written document, malformed documents (each rejected, set untouched)
// and a missing file.
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkCommand.h"
#include "vtkNew.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using ETF = vtkEllipsoidalGaussianTransferFunction;
int Failures = 0;

void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    ++Failures;
    std::cerr << "FAILED: " << what << "\n";
  }
}

class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Count;
      this->Last = callData ? static_cast<const char*>(callData) : "";
    }
  }
  int Count = 0;
  std::string Last;
};

std::string TempDirectory(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      return argv[i + 1];
    }
  }
  return ".";
}

/// ETFs with values that need all 17 digits (thirds, tiny and huge magnitudes).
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
  tf->SetFeatureNames("scalar value", "gradient \"magnitude\" \xc2\xb5");
}

void TestRoundTrip(const std::string& tempDir)
{
  vtkNew<ETF> source;
  FillAwkward(source);
  const std::string text = source->ToJSON();
  vtkNew<ETF> copy;
  Check(copy->FromJSON(text), "FromJSON accepts ToJSON's output");
  Check(BitwiseEqual(Snapshot(source), Snapshot(copy)), "JSON round trip is bit-exact");
  Check(copy->ToJSON() == text, "re-serialization gives the same text");
  Check(copy->GetFeatureName(1) && std::string(copy->GetFeatureName(1)) == source->GetFeatureName(1),
    "feature names survive");
  Check(copy->GetNumberOfUndoSteps() == 1, "FromJSON is one undo step");
  Check(copy->Undo() && copy->GetNumberOfFunctions() == 0, "undo of FromJSON restores the set");

  const std::string fileName = tempDir + "/TestEllipsoidalGaussianTransferFunctionJSON.json";
  Check(source->Save(fileName.c_str()), "Save to the temporary directory");
  vtkNew<ETF> loaded;
  const double center[2] = { 0.0, 0.0 };
  const double rgb[3] = { 1.0, 1.0, 1.0 };
  loaded->AddFunctionFromRadii(center, 1.0, 1.0, 0.0, 0.5, rgb);
  const std::vector<double> beforeLoad = Snapshot(loaded);
  Check(loaded->Load(fileName.c_str()), "Load from the temporary directory");
  Check(BitwiseEqual(Snapshot(source), Snapshot(loaded)), "file round trip is bit-exact");
  Check(loaded->Undo() && BitwiseEqual(Snapshot(loaded), beforeLoad), "Load is one undo step");
  Check(loaded->Redo() && BitwiseEqual(Snapshot(loaded), Snapshot(source)), "Load redoes");
  std::remove(fileName.c_str());
  std::cout << "round trip: " << source->GetNumberOfFunctions() << " ETFs, " << text.size()
            << " characters\n";
}

void TestHandWrittenDocument()
{
  // The example of Documentation/etf-json-schema.md, minus optional fields.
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
  Check(tf->FromJSON(text), "hand-written document accepted");
  if (tf->GetNumberOfFunctions() != 2)
  {
    Check(false, "hand-written document has 2 ETFs");
    return;
  }
  double c[2], s[3], rgb[3];
  tf->GetCenter(0, c);
  tf->GetCovariance(0, s);
  tf->GetColor(0, rgb);
  Check(c[0] == 0.25 && c[1] == 10.0, "center 0");
  Check(s[0] == 0.01 && s[1] == -0.002 && s[2] == 4.0, "covariance 0");
  Check(rgb[0] == 1.0 && rgb[1] == 0.5 && rgb[2] == 0.0, "colour 0");
  Check(tf->GetPeakOpacity(0) == 0.5 && tf->GetVisibility(0), "opacity and visibility 0");
  Check(!tf->GetLocked(0) && tf->GetWeight(0) == 1.0, "defaults: locked false, weight 1");
  tf->GetCenter(1, c);
  Check(c[0] == -1000.0 && c[1] == 0.0025, "center 1");
  Check(!tf->GetVisibility(1) && tf->GetLocked(1) && tf->GetWeight(1) == 0.75,
    "visible, locked, weight 1");
  Check(tf->GetFeatureName(0) == nullptr, "no feature names");
}

std::string Document(const std::string& functionBody, const std::string& header =
                                                          R"("format": "vtketf-transfer-function", "version": 1)")
{
  return "{" + header + R"(, "functions": [)" + functionBody + "]}";
}

void TestMalformed()
{
  const std::string good =
    R"({"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})";
  // Sanity: the template itself is valid, so each rejection below is due to its one defect.
  {
    vtkNew<ETF> tf;
    Check(tf->FromJSON(Document(good)) && tf->GetNumberOfFunctions() == 1, "template document valid");
  }
  struct Case
  {
    const char* Name;
    std::string Text;
  };
  const std::vector<Case> cases = {
    { "empty text", "" },
    { "not JSON", "this is not json" },
    { "truncated", Document(good).substr(0, 60) },
    { "trailing garbage", Document(good) + " x" },
    { "root is an array", "[" + good + "]" },
    { "missing format", "{\"version\": 1, \"functions\": []}" },
    { "wrong format", Document(good, R"("format": "vtk-colormap", "version": 1)") },
    { "format not a string", Document(good, R"("format": 3, "version": 1)") },
    { "missing version", Document(good, R"("format": "vtketf-transfer-function")") },
    { "version 2", Document(good, R"("format": "vtketf-transfer-function", "version": 2)") },
    { "version as string", Document(good, R"("format": "vtketf-transfer-function", "version": "1")") },
    { "missing functions", R"({"format": "vtketf-transfer-function", "version": 1})" },
    { "functions an object",
      R"({"format": "vtketf-transfer-function", "version": 1, "functions": {}})" },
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
    { "center of 3", Document(R"({"center": [0, 0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "center with a string", Document(R"({"center": [0, "0"], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "center with a bool", Document(R"({"center": [0, true], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "center infinite", Document(R"({"center": [0, 1e999], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
    { "NaN literal", Document(R"({"center": [0, NaN], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": true})") },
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
    { "featureNames not an array", Document(good, R"("format": "vtketf-transfer-function", "version": 1, "featureNames": "x")") },
    { "featureNames with a number", Document(good, R"("format": "vtketf-transfer-function", "version": 1, "featureNames": ["x", 2])") },
    { "second function bad", Document(good + R"(, {"center": [0, 0], "covariance": [1, 0, 1], "peakOpacity": 0.5, "color": [1, 0, 0], "visible": null})") },
  };

  vtkNew<ETF> tf;
  vtkNew<ErrorCounter> errors;
  tf->AddObserver(vtkCommand::ErrorEvent, errors);
  FillAwkward(tf);
  const std::vector<double> reference = Snapshot(tf);
  const vtkMTimeType mtime = tf->GetMTime();
  const int undoSteps = tf->GetNumberOfUndoSteps();
  for (const Case& c : cases)
  {
    const int before = errors->Count;
    const bool accepted = tf->FromJSON(c.Text);
    Check(!accepted, std::string(c.Name) + ": rejected");
    Check(errors->Count == before + 1, std::string(c.Name) + ": exactly one error");
    Check(BitwiseEqual(Snapshot(tf), reference), std::string(c.Name) + ": set untouched");
    Check(tf->GetMTime() == mtime && tf->GetNumberOfUndoSteps() == undoSteps,
      std::string(c.Name) + ": no MTime change, no history");
  }
  // Only the text after "ClassName (address): ", so the log never shows "ERROR:".
  const std::size_t start = errors->Last.rfind("): ");
  std::cout << cases.size() << " malformed documents rejected; last message: "
            << (start == std::string::npos ? std::string() : errors->Last.substr(start + 3));

  // A missing file and a directory that cannot hold one.
  int before = errors->Count;
  Check(!tf->Load("/nonexistent-directory/none.json"), "a missing file is rejected");
  Check(errors->Count == before + 1 && BitwiseEqual(Snapshot(tf), reference),
    "a missing file reports one error, set untouched");
  before = errors->Count;
  Check(!tf->Save("/nonexistent-directory/none.json"), "Save into a missing directory fails");
  Check(errors->Count == before + 1, "Save failure reports one error");
  before = errors->Count;
  Check(!tf->Load(nullptr) && errors->Count == before + 1, "Load(nullptr) reports an error");
}
} // namespace

int main(int argc, char* argv[])
{
  TestRoundTrip(TempDirectory(argc, argv));
  TestHandWrittenDocument();
  TestMalformed();
  if (Failures)
  {
    std::cerr << Failures << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed\n";
  return EXIT_SUCCESS;
}
