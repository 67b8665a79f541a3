// names.cpp — the rule for names that become file names or column headers (names.hpp).
#include "vbi/core/names.hpp"

#include <cctype>

#include <fmt/format.h>

#include "vbi/core/config.hpp"

namespace vbi {

std::string NameProblem(std::string_view name) {
  if (name.empty()) return "must not be empty";
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.' && c != '+') {
      const std::string shown = c == ' '    ? std::string("a space")
                                : c == '\n' ? std::string("a newline")
                                : std::isprint(static_cast<unsigned char>(c))
                                    ? fmt::format("'{}'", c)
                                    : fmt::format("byte 0x{:02x}", static_cast<unsigned char>(c));
      return fmt::format("{} is not allowed in a name (it becomes part of output file names and "
                         "column headers: use letters, digits and _ - . +)",
                         shown);
    }
  if (name.front() == '.') return "must not start with '.' (it becomes part of output file names)";
  if (name.find("..") != std::string_view::npos)
    return "must not contain \"..\" (it becomes part of output file names)";
  return {};
}

void CheckName(const ConfigTable& t, std::string_view key, std::string_view name) {
  if (const std::string p = NameProblem(name); !p.empty()) t.Error(key, p);
}

}  // namespace vbi
