// Command-line options of the test programs: "-D DATA_DIR", "-B BASELINE_DIR"
// and the like, as vtketf_add_cxx_tests passes them.
#ifndef etfTestArguments_h
#define etfTestArguments_h

#include <string>

namespace etf_test
{
/// The value after flag on the command line, or fallback when flag is absent.
inline std::string Argument(int argc, char* argv[], const char* flag, const char* fallback)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == flag)
    {
      return argv[i + 1];
    }
  }
  return fallback;
}
} // namespace etf_test

#endif
