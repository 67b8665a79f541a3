// fuzz_entries.cpp — the readers behind each fuzz target (fuzz_entries.hpp). Every entry
// swallows only the rejection its reader promises; anything else propagates, so libFuzzer sees
// it as a crash and the replay test as a failure. Files the readers name are resolved as if
// the input were a file of the shipped folders (bridges/, vehicles/, experiments/), so the
// seeds' references to real files still resolve.
#include "fuzz_entries.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/compare/channels.hpp"
#include "vbi/compare/measured_data.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/csv_table.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"
#include "vbi/road/profile_spec.hpp"
#include "vbi/study/experiment.hpp"
#include "vbi/vehicle/vehicle_file.hpp"
#include "vbi/commandline/option_checks.hpp"

namespace vbi::fuzz {
namespace {

const std::filesystem::path kSource = VBI_SOURCE_DIR;

// A result that breaks the reader's own promise: a bug, reported as one.
void Require(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("fuzz: reader broke its contract: ") + what);
}

void Bridge(std::string_view in) {
  try {
    ParseBridge(in, kSource / "bridges" / "fuzz.toml");
  } catch (const InputError&) {
  }
}

void Vehicle(std::string_view in) {
  try {
    // As LoadVehicleFile, from text.
    ConfigDocument doc = ConfigDocument::Parse(in, kSource / "vehicles" / "fuzz.toml");
    try {
      ReadVehicle(doc.Root());
    } catch (const InputError&) {
      doc.Finish();
      throw;
    }
    doc.Finish();
  } catch (const InputError&) {
  }
}

void Experiment(std::string_view in) {
  try {
    ParseExperiment(in, kSource / "experiments" / "fuzz.toml");
  } catch (const InputError&) {
  }
}

void Units(std::string_view in) {
  Quantity q;
  try {
    q = ParseQuantity(in);
  } catch (const std::invalid_argument&) {
    return;
  }
  Require(std::isfinite(q.si), "ParseQuantity returned a value that is not finite");
  DescribeDim(q.dim);
  SiSymbol(q.dim);
}

void CsvText(std::string_view in) {
  {
    CsvProblems problems("fuzz.csv");
    const CsvTable t = ParseCsvTable(in, "fuzz.csv", problems);
    for (const CsvTable::Row& r : t.rows)
      Require(problems.count() > 0 || r.fields.size() == t.header.size(),
              "a CsvTable row without problems has a different width than the header");
    try {
      problems.ThrowIfAny();
    } catch (const InputError&) {
    }
  }
  CsvProblems problems("fuzz.csv");
  const NumericCsv n = ParseNumericCsv(in, "fuzz.csv", problems);
  Require(n.data.size() == n.lines.size() * n.header.size(), "NumericCsv data is not rows x cols");
  for (double v : n.data) Require(std::isfinite(v), "NumericCsv holds a value that is not finite");
  try {
    problems.ThrowIfAny();
  } catch (const InputError&) {
  }
}

// The channels of the unit tests' truck (two axles, a tandem, a hitch) and three gauges.
const ModelChannels& Model() {
  static const ModelChannels m({"1R", "1L", "2R", "2L", "3R", "4R", "3L", "4L"},
                               {{"1R", "suspension"}, {"1L", "suspension"}, {"2R", "suspension"},
                                {"2L", "suspension"}, {"34R", "suspension"},
                                {"34L", "suspension"}, {"fifth_wheel", "hitch"}},
                               {"G1", "G2", "G3"});
  return m;
}

void Measured(std::string_view in) {
  MeasuredData d;
  try {
    d = ParseMeasuredData(in, "fuzz.csv", Model());
  } catch (const InputError&) {
    return;
  }
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    Require(std::isfinite(d.t[i]), "a measured time is not finite");
    Require(i == 0 || d.t[i] > d.t[i - 1], "measured times do not strictly increase");
  }
  for (const MeasuredChannel& c : d.channels) {
    Require(c.values.size() == d.t.size(), "a measured channel's length differs from the time's");
    for (double v : c.values) Require(std::isfinite(v), "a measured value is not finite");
  }
}

// ReadProfileCsv reads a file: give it the input as an anonymous in-memory file.
void ProfileCsv(std::string_view in) {
  const int fd = memfd_create("fuzz_profile.csv", 0);
  Require(fd >= 0, "memfd_create failed");
  for (std::size_t done = 0; done < in.size();) {
    const ssize_t w = write(fd, in.data() + done, in.size() - done);
    if (w < 0 && errno == EINTR) continue;
    Require(w > 0, "write to the in-memory file failed");
    done += static_cast<std::size_t>(w);
  }
  ProfileSamples p;
  try {
    p = ReadProfileCsv("/proc/self/fd/" + std::to_string(fd));
  } catch (const InputError&) {
    close(fd);
    return;
  }
  close(fd);
  Require(p.s.size() == p.z.size() && p.s.size() >= 2, "a profile needs two samples");
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    Require(std::isfinite(p.s[i]) && std::isfinite(p.z[i]), "a profile sample is not finite");
    // What vbi profile's periodogram and IRI need: values within the reader's bounds.
    Require(std::abs(p.z[i]) <= kMaxProfileElevation && std::abs(p.s[i]) <= kMaxProfileStation,
            "a profile sample is beyond the reader's bounds");
    Require(i == 0 || p.s[i] > p.s[i - 1], "profile stations do not strictly increase");
  }
}

// A command-line option value through the validators every subcommand declares its options
// with (src/vbi/commandline/option_checks.hpp): the first byte picks one, the rest is the value. A
// validator returns "" or a message, never throws; a message is short whatever the value; an
// accepted value is what the option's conversion then reads (decimal, in range, finite).
void OptionValue(std::string_view in) {
  if (in.empty()) return;
  struct Check {
    CLI::Validator v;
    int kind;  // 0 integer [0, 4096], 1 unsigned 64, 2 number (0, 1e6], 3 time > 0, 4 list, 5 text
  };
  static const std::vector<Check> checks = {
      {cli::Integer(0, 4096, "worker threads"), 0},
      {cli::Unsigned64("seed"), 1},
      {cli::Number(0, 1e6, true, "rate"), 2},
      {cli::QuantityOf(dim::kTime, true, "0.5 ms"), 3},
      {cli::List(cli::Integer(1, 200, "mph"), "10,30"), 4},
      {cli::List(cli::QuantityOf(dim::kVelocity, true, "30 mph"), "30 mph"), 4},
      {cli::List(CLI::IsMember({"A", "B", "C"}), "A,B"), 4},
      {cli::NonEmpty("--out x"), 5},
  };
  const Check& c = checks[static_cast<unsigned char>(in[0]) % checks.size()];
  std::string value(in.substr(1));
  const std::string message = c.v(value);
  Require(message.size() < 2000, "an option message echoes a huge value");
  if (!message.empty()) return;
  switch (c.kind) {
    case 0: {
      char* end = nullptr;
      errno = 0;
      const long long x = std::strtoll(value.c_str(), &end, 10);
      Require(errno == 0 && *end == '\0' && x >= 0 && x <= 4096, "an accepted integer is not one in range");
      break;
    }
    case 1: {
      char* end = nullptr;
      errno = 0;
      std::strtoull(value.c_str(), &end, 10);
      Require(errno == 0 && *end == '\0' && value.find('-') == std::string::npos, "an accepted seed is not one");
      break;
    }
    case 2: {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      Require(*end == '\0' && std::isfinite(x) && x > 0 && x <= 1e6, "an accepted number is not one in range");
      break;
    }
    case 3: {
      const Quantity q = ParseQuantity(value);  // accepted: must parse
      Require(q.dim == dim::kTime && std::isfinite(q.si) && q.si > 0, "an accepted time is not one");
      break;
    }
    case 4:
      Require(!cli::SplitList(value).empty(), "an accepted list has no item");
      break;
    default:
      Require(!value.empty(), "an accepted text is empty");
  }
}

}  // namespace

const std::vector<Entry>& Entries() {
  static const std::vector<Entry> entries = {
      {"bridge", "a bridge file (ParseBridge)", Bridge},
      {"vehicle", "a vehicle file (ConfigDocument + ReadVehicle)", Vehicle},
      {"experiment", "an experiment file (ParseExperiment)", Experiment},
      {"units", "a quantity with units (ParseQuantity)", Units},
      {"csv", "generic CSV (ParseCsvTable, ParseNumericCsv)", CsvText},
      {"measured", "a measured time-history CSV (ParseMeasuredData)", Measured},
      {"profile_csv", "a measured-profile CSV (ReadProfileCsv)", ProfileCsv},
      {"option_values", "a command-line option value (src/vbi/commandline/option_checks.hpp)", OptionValue},
  };
  return entries;
}

const Entry* FindEntry(std::string_view name) {
  for (const Entry& e : Entries())
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace vbi::fuzz
