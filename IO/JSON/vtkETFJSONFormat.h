// The vocabulary of the ETF JSON documents (Documentation/etf-json-schema.md),
// shared by vtkETFJSONReader and vtkETFJSONWriter. Private to the module.
#ifndef vtkETFJSONFormat_h
#define vtkETFJSONFormat_h

#include <cstddef>
#include <string>

namespace vtketf_json
{
constexpr const char* FormatName = "vtketf-transfer-function";
/// What the writer writes; the reader reads versions 1 and 2.
constexpr int CurrentVersion = 2;

/// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most
/// U+10FFFF), without U+0000 (the feature space keeps C strings). JSON text is
/// UTF-8; jsoncpp passes other bytes through, and its writer would turn them
/// into different characters, so both sides insist (the fuzzer found that).
inline bool IsValidText(const std::string& text)
{
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;)
  {
    const unsigned char c = s[i];
    if (c == 0)
    {
      return false;
    }
    if (c < 0x80)
    {
      ++i;
      continue;
    }
    int length = 0;
    unsigned char low = 0x80, high = 0xBF; // the allowed range of the 2nd byte
    if (c >= 0xC2 && c <= 0xDF)
    {
      length = 2;
    }
    else if (c >= 0xE0 && c <= 0xEF)
    {
      length = 3;
      low = c == 0xE0 ? 0xA0 : 0x80;
      high = c == 0xED ? 0x9F : 0xBF;
    }
    else if (c >= 0xF0 && c <= 0xF4)
    {
      length = 4;
      low = c == 0xF0 ? 0x90 : 0x80;
      high = c == 0xF4 ? 0x8F : 0xBF;
    }
    if (length == 0 || i + length > n || s[i + 1] < low || s[i + 1] > high)
    {
      return false;
    }
    for (int k = 2; k < length; ++k)
    {
      if (s[i + k] < 0x80 || s[i + k] > 0xBF)
      {
        return false;
      }
    }
    i += length;
  }
  return true;
}
} // namespace vtketf_json

#endif
// VTK-HeaderTest-Exclude: vtkETFJSONFormat.h
