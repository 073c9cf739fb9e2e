#ifndef ljcz_tests_test_tools_h
#define ljcz_tests_test_tools_h

/**
 * Minimal checks for the ljcz unit tests (no external framework).
 *
 *   CHECK(condition)                       a plain truth check
 *   CHECK_REL(value, expected, tolerance)  |value - expected| <= tolerance |expected|
 *   CHECK_ABS(value, expected, tolerance)  |value - expected| <= tolerance
 *   CHECK_LE(value, bound)                 value <= bound (errors, residuals)
 *   CHECK_FINITE(value)                    neither NaN nor Inf
 *
 * Every failure prints the file, line, expression, value, expected value and
 * tolerance and is counted; a test ends with `return ljcz::test::finish();`
 * (or uses LJCZ_TEST_MAIN), which prints a summary and returns 1 when any
 * check failed or an exception escaped.
 */

#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

namespace ljcz::test
{
struct Counters
{
  unsigned int checks   = 0;
  unsigned int failures = 0;
  /// Failures beyond this many are counted but not printed.
  unsigned int print_limit = 50;
};

inline Counters &
counters()
{
  static Counters c;
  return c;
}

/// Record one check; print the details when it failed.
inline bool
record(const bool         passed,
       const char        *file,
       const int          line,
       const std::string &expression,
       const std::string &details)
{
  Counters &c = counters();
  ++c.checks;
  if (!passed)
    {
      ++c.failures;
      if (c.failures <= c.print_limit)
        std::printf("FAILED %s:%d: %s\n    %s\n", file, line, expression.c_str(), details.c_str());
    }
  return passed;
}

template <class... Args>
std::string
format(const char *pattern, const Args... args)
{
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), pattern, args...);
  return buffer;
}

inline bool
check_relative(const double value,
               const double expected,
               const double tolerance,
               const char  *file,
               const int    line,
               const char  *expression)
{
  const double error = std::abs(value - expected);
  const bool   ok    = std::isfinite(value) && error <= tolerance * std::abs(expected);
  return record(ok,
                file,
                line,
                expression,
                format("value %.17g, expected %.17g, relative error %.3e > tolerance %.3e",
                       value,
                       expected,
                       expected != 0. ? error / std::abs(expected) : error,
                       tolerance));
}

inline bool
check_absolute(const double value,
               const double expected,
               const double tolerance,
               const char  *file,
               const int    line,
               const char  *expression)
{
  const double error = std::abs(value - expected);
  const bool   ok    = std::isfinite(value) && error <= tolerance;
  return record(ok,
                file,
                line,
                expression,
                format("value %.17g, expected %.17g, error %.3e > tolerance %.3e",
                       value,
                       expected,
                       error,
                       tolerance));
}

inline bool
check_less_equal(const double value,
                 const double bound,
                 const char  *file,
                 const int    line,
                 const char  *expression)
{
  const bool ok = std::isfinite(value) && value <= bound;
  return record(ok, file, line, expression, format("value %.17g, expected <= %.17g", value, bound));
}

inline bool
check_true(const bool condition, const char *file, const int line, const std::string &expression)
{
  return record(condition, file, line, expression, "condition is false");
}

/// Summary line; the exit status of the test.
inline int
finish()
{
  const Counters &c = counters();
  std::printf("%u checks, %u failed\n", c.checks, c.failures);
  return c.failures == 0 && c.checks > 0 ? 0 : 1;
}

/// Run a test body, turning an escaped exception into a failure.
inline int
run(const std::function<void()> &body)
{
  try
    {
      body();
    }
  catch (const std::exception &error)
    {
      record(false, __FILE__, __LINE__, "exception", error.what());
    }
  catch (...)
    {
      record(false, __FILE__, __LINE__, "exception", "unknown exception");
    }
  return finish();
}
} // namespace ljcz::test

#define CHECK(condition) ::ljcz::test::check_true((condition), __FILE__, __LINE__, #condition)
#define CHECK_MSG(condition, message)                                                              \
  ::ljcz::test::check_true(                                                                        \
      (condition), __FILE__, __LINE__, std::string(#condition) + " [" + (message) + "]")
#define CHECK_REL(value, expected, tolerance)                                                      \
  ::ljcz::test::check_relative((value), (expected), (tolerance), __FILE__, __LINE__, #value)
#define CHECK_ABS(value, expected, tolerance)                                                      \
  ::ljcz::test::check_absolute((value), (expected), (tolerance), __FILE__, __LINE__, #value)
#define CHECK_LE(value, bound)                                                                     \
  ::ljcz::test::check_less_equal((value), (bound), __FILE__, __LINE__, #value " <= " #bound)
#define CHECK_FINITE(value)                                                                        \
  ::ljcz::test::check_true(std::isfinite(value), __FILE__, __LINE__, "isfinite(" #value ")")

/// `LJCZ_TEST_MAIN(body)` defines main() running `void body()`.
#define LJCZ_TEST_MAIN(body)                                                                       \
  int main()                                                                                       \
  {                                                                                                \
    return ::ljcz::test::run(body);                                                                \
  }

#endif
