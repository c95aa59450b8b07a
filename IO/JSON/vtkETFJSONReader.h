/**
 * @class   vtkETFJSONReader
 * @brief   reads an ETF set from a JSON document (schema versions 1 and 2)
 *
 * A source whose output is a vtkEllipsoidalGaussianTransferFunction, read from
 * FileName or, with ReadFromInputString on, from InputString (the schema is in
 * Documentation/etf-json-schema.md). ReadInto() reads into an existing,
 * edited set instead, as ONE undoable edit of it.
 *
 * A document with any defect is rejected as a whole with one vtkErrorMacro
 * naming the defect; nothing is changed (ReadInto's target keeps its ETFs, its
 * feature space, its history and its MTime; Update leaves an empty output).
 * Limits, checked before the work they bound:
 * - GetMaximumDocumentSize() bytes (16 MiB; our writer needs about 1.3 MiB
 *   for the largest set accepted). A file is read in chunks until one byte
 *   past the limit, so an endless stream (/dev/zero) fails in milliseconds
 *   with bounded memory.
 * - GetMaximumNumberOfFunctions() ETFs (4096) and GetMaximumNumberOfValues()
 *   JSON values (262,144: 64 per ETF), counted by a scan of the text before
 *   jsoncpp builds its tree: a 100,000-ETF document is refused in a few
 *   milliseconds instead of being parsed for seconds and hundreds of MiB.
 * - GetMaximumNestingDepth() levels (64; the schema needs 4): jsoncpp's
 *   stackLimit, whose exception (like every jsoncpp exception) is caught and
 *   reported, so a 1000-deep document is an error, not an abort.
 *
 * Numbers: a non-zero number too small for a double (1e-400) is an error, not
 * 0; one too large (1e400) is an error, not inf. "version" must be an integer
 * (1.0 is rejected); "featureNames" (version 1) and "axes" (version 2) must
 * have exactly 2 entries.
 */
#ifndef vtkETFJSONReader_h
#define vtkETFJSONReader_h

#include "vtkAlgorithm.h"
#include "vtketfIOJSONModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For the input string

class vtkEllipsoidalGaussianTransferFunction;

class VTKETFIOJSON_EXPORT vtkETFJSONReader : public vtkAlgorithm
{
public:
  static vtkETFJSONReader* New();
  vtkTypeMacro(vtkETFJSONReader, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The file to read (when ReadFromInputString is off). */
  vtkSetStringMacro(FileName);
  /** The file to read. */
  vtkGetStringMacro(FileName);

  /** The document itself, read instead of FileName when ReadFromInputString is on. */
  void SetInputString(const std::string& text);
  /** The document given with SetInputString. */
  std::string GetInputString();
  /** Read InputString instead of FileName. Initial value off. */
  vtkSetMacro(ReadFromInputString, bool);
  /** Whether InputString is read instead of FileName. */
  vtkGetMacro(ReadFromInputString, bool);
  /** Read InputString instead of FileName. */
  vtkBooleanMacro(ReadFromInputString, bool);

  /** The set read by the last Update() (empty after a failed read). */
  vtkEllipsoidalGaussianTransferFunction* GetOutput();

  /**
   * Read the document now and replace target's ETFs and feature space by it
   * as ONE undoable edit of target (a document equal to target changes
   * nothing). On failure: false, one vtkErrorMacro, and target, its history
   * and its MTime are untouched. Does not touch GetOutput().
   */
  bool ReadInto(vtkEllipsoidalGaussianTransferFunction* target);

  /** Why the last read failed ("" after a success). */
  const char* GetLastError();

  /** 16 MiB: the largest document read (see the class comment). */
  static long long GetMaximumDocumentSize() { return 16LL << 20; }
  /** 4096: the most ETFs a document may hold. */
  static int GetMaximumNumberOfFunctions() { return 4096; }
  /** 262,144: the most JSON values (numbers, strings, arrays, ...) a document may hold. */
  static int GetMaximumNumberOfValues() { return 64 * 4096; }
  /** 64: the deepest nesting of arrays and objects read. */
  static int GetMaximumNestingDepth() { return 64; }

protected:
  vtkETFJSONReader();
  ~vtkETFJSONReader() override;

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  bool ReadFromInputString = false;

private:
  vtkETFJSONReader(const vtkETFJSONReader&) = delete;
  void operator=(const vtkETFJSONReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
