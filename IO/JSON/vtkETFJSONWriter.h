/**
 * @class   vtkETFJSONWriter
 * @brief   writes an ETF set as a JSON document (schema version 2), atomically
 *
 * The input is a vtkEllipsoidalGaussianTransferFunction (SetInputData or a
 * pipeline connection); the document holds its ETFs and its feature space
 * (Documentation/etf-json-schema.md). Doubles are written with 17 significant
 * digits, so vtkETFJSONReader reads every value back bit-identical.
 *
 * Writing a file never loses the previous one: the document goes to a new
 * temporary file beside FileName (".<name>.tmp-<pid>-<n>", with the old
 * file's permissions), every write is checked, the file is fsync'ed and closed,
 * and only then renamed over FileName (a symbolic link to an existing file is
 * followed, so it keeps pointing at the file). On any failure (disk full, a file-size limit,
 * a missing directory) Write() returns 0 with one vtkErrorMacro, the old file
 * is untouched and the temporary file is removed. POSIX only.
 *
 * With WriteToOutputString on, the document goes to GetOutputString() instead.
 */
#ifndef vtkETFJSONWriter_h
#define vtkETFJSONWriter_h

#include "vtkWriter.h"
#include "vtketfIOJSONModule.h" // For export macro

#include <string> // For the output string

class vtkEllipsoidalGaussianTransferFunction;

class VTKETFIOJSON_EXPORT vtkETFJSONWriter : public vtkWriter
{
public:
  static vtkETFJSONWriter* New();
  vtkTypeMacro(vtkETFJSONWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The file to write (when WriteToOutputString is off). */
  vtkSetStringMacro(FileName);
  /** The file to write. */
  vtkGetStringMacro(FileName);

  /** Write into GetOutputString() instead of FileName. Initial value off. */
  vtkSetMacro(WriteToOutputString, bool);
  /** Whether the document goes to GetOutputString(). */
  vtkGetMacro(WriteToOutputString, bool);
  /** Write into GetOutputString() instead of FileName. */
  vtkBooleanMacro(WriteToOutputString, bool);
  /** The document of the last Write() with WriteToOutputString on. */
  std::string GetOutputString() { return this->OutputString; }

  /**
   * Convenience: make set the input and Write(). Returns true on success
   * (Write() returned 1).
   */
  bool WriteSet(vtkEllipsoidalGaussianTransferFunction* set);

  /**
   * The document for set, as Write() would write it (no file involved).
   * Check(set) first: a name that is not UTF-8 would not read back.
   */
  static std::string ToString(vtkEllipsoidalGaussianTransferFunction* set);
  /**
   * Why set cannot be written ("" when it can): JSON text is UTF-8, so a
   * feature-space array name or label that is not is refused, not mangled.
   */
  static std::string Check(vtkEllipsoidalGaussianTransferFunction* set);

protected:
  vtkETFJSONWriter();
  ~vtkETFJSONWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  bool WriteToOutputString = false;
  std::string OutputString;

private:
  vtkETFJSONWriter(const vtkETFJSONWriter&) = delete;
  void operator=(const vtkETFJSONWriter&) = delete;
};

#endif
