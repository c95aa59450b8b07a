// The vocabulary of the ETF JSON documents (Documentation/etf-json-schema.md),
// shared by vtkETFJSONReader and vtkETFJSONWriter. Private to the module.
#ifndef vtkETFJSONFormat_h
#define vtkETFJSONFormat_h

namespace vtketf_json
{
constexpr const char* FormatName = "vtketf-transfer-function";
/// What the writer writes; the reader reads versions 1 and 2.
constexpr int CurrentVersion = 2;
} // namespace vtketf_json

#endif
// VTK-HeaderTest-Exclude: vtkETFJSONFormat.h
