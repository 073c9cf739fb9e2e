#include <ljcz/base/json_writer.h>
#include <ljcz/base/parameter_checks.h>

#include <deal.II/base/exceptions.h>

#include <sstream>

namespace ljcz
{
void
check_entry(const bool         condition,
            const std::string &entry,
            const double       value,
            const std::string &expected)
{
  check_entry(condition, entry, json_number(value), expected);
}

void
check_entry(const bool         condition,
            const std::string &entry,
            const std::string &value,
            const std::string &expected)
{
  AssertThrow(condition, dealii::ExcMessage(entry + " = " + value + ": expected " + expected));
}

std::string
one_line_message(const std::exception &exception)
{
  std::ostringstream text;
  if (const auto *deal_exception = dynamic_cast<const dealii::ExceptionBase *>(&exception))
    deal_exception->print_info(text);
  else
    text << exception.what();

  // Collapse the layout of multi-line messages into single spaces.
  std::string line;
  bool        pending_space = false;
  for (const char c : text.str())
    if (c == '\n' || c == ' ' || c == '\t' || c == '\r')
      pending_space = !line.empty();
    else
      {
        if (pending_space)
          line += ' ';
        pending_space = false;
        line += c;
      }
  return line;
}
} // namespace ljcz
