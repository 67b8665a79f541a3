// option_checks.hpp — the one place where command-line option values are checked, for every
// subcommand: CLI11 validators whose messages follow the project's style (the value as typed
// and the rule it breaks; CLI11 puts the option's name in front), so a bad value is
// `error: --noise: "nan": must be a finite number >= 0 ...` with exit 2, never an internal
// error. Numbers are decimal only (CLI11 itself would take "0x10" as 16 and "010" as 8, and a
// negative value for an unsigned option as 2^64 - 1).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "vbi/core/units.hpp"

namespace vbi::cli {

/// A decimal integer in [lo, hi] ("7", "-3"; not "0x7", "7.0", "1e3"). `what` says what it is.
CLI::Validator Integer(long long lo, long long hi, const std::string& what);
/// A decimal unsigned 64-bit integer (a seed): 0 to 18446744073709551615, no sign.
CLI::Validator Unsigned64(const std::string& what);
/// A finite decimal number in [lo, hi] (`lo_open`: lo excluded). `what` names the unit/meaning.
CLI::Validator Number(double lo, double hi, bool lo_open, const std::string& what);
/// A quantity with a unit of dimension `d` ("0.5 ms", "60 m"), finite, > 0 if `positive`
/// (else >= 0); `example` is shown in the message.
CLI::Validator QuantityOf(const Dim& d, bool positive, const std::string& example);
/// A non-empty text (a path or a name); `example` is shown in the message.
CLI::Validator NonEmpty(const std::string& example);
/// An existing file that is not a folder.
CLI::Validator ExistingFile();
/// A comma-separated list: at least one item, no empty item, no item twice, each item
/// passing `item` (its message prefixed by the item).
CLI::Validator List(const CLI::Validator& item, const std::string& example);
/// Any item (for List when only the list's shape is checked).
CLI::Validator AnyText();

/// The items of a comma-separated list, each trimmed of spaces; empty items dropped.
std::vector<std::string> SplitList(const std::string& text);

}  // namespace vbi::cli
