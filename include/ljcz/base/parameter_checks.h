#ifndef ljcz_base_parameter_checks_h
#define ljcz_base_parameter_checks_h

#include <string>

namespace ljcz
{
/**
 * Stop before any work when a user input is unusable. The message is one line
 * that names the entry (with its subsection path), the value and what was
 * expected, e.g. "Cohesive law/Lennard-Jones/Tensile strength = -1: expected > 0 (Pa)".
 */
void
check_entry(bool condition, const std::string &entry, double value, const std::string &expected);

void
check_entry(bool               condition,
            const std::string &entry,
            const std::string &value,
            const std::string &expected);

/// A deal.II or standard exception as one line (ParameterHandler's messages span many).
std::string
one_line_message(const std::exception &exception);
} // namespace ljcz

#endif
