// vtkETFJSONWriter never loses the previous file (issue 8 item 4): a write
// that fails part way (RLIMIT_FSIZE in a forked child, SIGXFSZ ignored, as a
// full disk would) reports one error, leaves the old file loading as before
// and leaves no temporary file; a successful write keeps the file's
// permissions and a symbolic link; missing directories and non-files fail.
#include "vtkETFFeatureSpace.h"
#include "vtkETFJSONReader.h"
#include "vtkETFJSONWriter.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"
#include "etfTransferFunctionSnapshot.h"

#include "vtkNew.h"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
using ETF = vtkEllipsoidalGaussianTransferFunction;

void Fill(ETF* tf, int count, double opacity)
{
  const double rgb[3] = { 0.25, 0.5, 1.0 };
  for (int j = 0; j < count; ++j)
  {
    const double center[2] = { 1.0 / (j + 3.0), 2.0 * j };
    tf->AddFunctionFromRadii(center, 1.0 + j, 0.5, 7.0 * j, opacity, rgb);
  }
}

bool ReadFile(const std::string& name, ETF* target)
{
  vtkNew<vtkETFJSONReader> reader;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(reader);
  reader->SetFileName(name.c_str());
  return reader->ReadInto(target);
}

/// Files in directory whose name starts with prefix (the writer's temporaries).
int CountFiles(const std::string& directory, const std::string& prefix)
{
  int count = 0;
  if (DIR* dir = opendir(directory.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      count += std::string(entry->d_name).compare(0, prefix.size(), prefix) == 0 ? 1 : 0;
    }
    closedir(dir);
  }
  return count;
}

/// In a child process: a file-size limit below the new document's size, so
/// the write fails part way. Returns the child's verdict: 0 when Write()
/// returned 0 with exactly one error.
int FailingWriteInChild(const std::string& fileName, ETF* bigger, rlim_t limit)
{
  std::cout.flush();
  const pid_t child = fork();
  if (child == 0)
  {
    // EFBIG from write() instead of being killed by SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit size = { limit, limit };
    setrlimit(RLIMIT_FSIZE, &size);
    vtkNew<vtkETFJSONWriter> writer;
    vtkNew<etf_test::MessageObserver> errors;
    errors->Observe(writer);
    writer->SetFileName(fileName.c_str());
    const bool written = writer->WriteSet(bigger);
    // Only the text after "vtkETFJSONWriter (address): ": the log must not show "ERROR:".
    const std::string& message = errors->GetLast();
    std::cout << "child: write " << (written ? "succeeded" : "failed") << ": "
              << message.substr(message.rfind("): ") == std::string::npos ? 0 : message.rfind("): ") + 3);
    std::cout.flush();
    _exit(!written && errors->GetErrors() == 1 && errors->LastContains("unchanged") ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

void TestFailingWriteKeepsTheOldFile(const std::string& tempDir)
{
  const std::string base = "TestETFJSONWriterAtomic.json";
  const std::string fileName = tempDir + "/" + base;
  std::remove(fileName.c_str());
  vtkNew<ETF> good;
  Fill(good, 20, 0.5);
  vtkNew<vtkETFJSONWriter> writer;
  writer->SetFileName(fileName.c_str());
  ETF_CHECK(writer->WriteSet(good));
  struct stat status;
  ETF_CHECK(stat(fileName.c_str(), &status) == 0);
  const auto goodSize = static_cast<rlim_t>(status.st_size);

  // A bigger set; the limit lets the write get half way through it.
  vtkNew<ETF> bigger;
  Fill(bigger, 200, 0.75);
  const std::size_t biggerSize = vtkETFJSONWriter::ToString(bigger).size();
  ETF_CHECK(biggerSize > 4 * goodSize);
  ETF_CHECK(FailingWriteInChild(fileName, bigger, biggerSize / 2) == 0);

  // The previous good file still loads, bit for bit, and no temporary is left.
  vtkNew<ETF> back;
  ETF_CHECK(ReadFile(fileName, back));
  ETF_CHECK(BitwiseEqual(Snapshot(back), Snapshot(good)));
  ETF_CHECK(stat(fileName.c_str(), &status) == 0 && static_cast<rlim_t>(status.st_size) == goodSize);
  ETF_CHECK(CountFiles(tempDir, "." + base + ".tmp-") == 0);

  // Without the limit the same write succeeds and replaces the file.
  ETF_CHECK(writer->WriteSet(bigger));
  ETF_CHECK(ReadFile(fileName, back) && BitwiseEqual(Snapshot(back), Snapshot(bigger)));
  ETF_CHECK(CountFiles(tempDir, "." + base + ".tmp-") == 0);
  std::remove(fileName.c_str());
  std::cout << "a write failing at " << biggerSize / 2 << " of " << biggerSize
            << " bytes left the previous " << goodSize << "-byte file intact\n";
}

void TestPermissionsAndLinks(const std::string& tempDir)
{
  vtkNew<ETF> set;
  Fill(set, 3, 0.5);
  vtkNew<vtkETFJSONWriter> writer;
  vtkNew<etf_test::MessageObserver> errors;
  errors->Observe(writer);

  // The file's permissions survive the replacement.
  const std::string fileName = tempDir + "/TestETFJSONWriterAtomicMode.json";
  writer->SetFileName(fileName.c_str());
  ETF_CHECK(writer->WriteSet(set));
  ETF_CHECK(chmod(fileName.c_str(), 0640) == 0);
  set->SetPeakOpacity(0, 0.25);
  ETF_CHECK(writer->WriteSet(set));
  struct stat status;
  ETF_CHECK(stat(fileName.c_str(), &status) == 0 && (status.st_mode & 07777) == 0640);

  // A symbolic link keeps pointing at the (replaced) file.
  const std::string link = tempDir + "/TestETFJSONWriterAtomicLink.json";
  std::remove(link.c_str());
  // Relative to the link's folder, as links usually are.
  ETF_CHECK(symlink("TestETFJSONWriterAtomicMode.json", link.c_str()) == 0);
  set->SetPeakOpacity(0, 0.125);
  writer->SetFileName(link.c_str());
  ETF_CHECK(writer->WriteSet(set));
  ETF_CHECK(lstat(link.c_str(), &status) == 0 && S_ISLNK(status.st_mode));
  vtkNew<ETF> back;
  ETF_CHECK(ReadFile(fileName, back) && back->GetPeakOpacity(0) == 0.125);
  ETF_CHECK(errors->GetErrors() == 0);

  // Failures: one error each, nothing created.
  for (const std::string& bad : { std::string("/nonexistent-directory/none.json"), tempDir,
         std::string("/dev/null"), std::string() })
  {
    const int before = errors->GetErrors();
    writer->SetFileName(bad.empty() ? nullptr : bad.c_str());
    ETF_CHECK(!writer->WriteSet(set));
    ETF_CHECK(errors->GetErrors() == before + 1);
    std::cout << "writing to '" << bad << "' fails: "
              << errors->GetLast().substr(errors->GetLast().rfind("): ") + 3);
  }
  // A label that is not UTF-8 is refused (JSON text is UTF-8), the file kept.
  writer->SetFileName(fileName.c_str());
  set->GetFeatureSpace()->SetAxisLabel(1, "speed \xeb");
  const int before = errors->GetErrors();
  ETF_CHECK(!writer->WriteSet(set) && errors->GetErrors() == before + 1);
  ETF_CHECK(errors->LastContains("UTF-8"));
  ETF_CHECK(ReadFile(fileName, back) && back->GetPeakOpacity(0) == 0.125);
  std::remove(link.c_str());
  std::remove(fileName.c_str());
}
} // namespace

int main(int argc, char* argv[])
{
  std::string tempDir = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      tempDir = argv[i + 1];
    }
  }
  TestFailingWriteKeepsTheOldFile(tempDir);
  TestPermissionsAndLinks(tempDir);
  return ETF_TEST_RESULT();
}
