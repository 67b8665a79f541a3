// model_record.cpp — OUT/model/: the input files as written, the overlay, the effective model.
#include "vbi/report/model_record.hpp"

#include <map>
#include <set>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace fs = std::filesystem;
namespace {

// Places every file of the record: the experiment at the top, the bridge in bridge/, the
// vehicles in vehicles/, every other referenced file or folder in data/; names stay those of
// the user's files (a vehicle's stem names sweep runs), "_2", "_3" added only on a clash.
class Layout {
 public:
  const std::string& Place(const fs::path& source, const std::string& folder) {
    const fs::path key = fs::weakly_canonical(source);
    if (auto it = where_.find(key); it != where_.end()) return it->second;
    const std::string stem = source.stem().string(), ext = source.extension().string();
    std::string name = source.filename().string();
    for (int k = 2; used_.count(Join(folder, name)); ++k) name = fmt::format("{}_{}{}", stem, k, ext);
    used_.insert(Join(folder, name));
    return where_.emplace(key, Join(folder, name)).first->second;
  }
  const std::string* Find(const fs::path& source) const {
    auto it = where_.find(fs::weakly_canonical(source));
    return it == where_.end() ? nullptr : &it->second;
  }

 private:
  static std::string Join(const std::string& folder, const std::string& name) {
    return folder.empty() ? name : folder + "/" + name;
  }
  std::map<fs::path, std::string> where_;
  std::set<std::string> used_;
};

// Does the entry apply to this document?
bool AppliesTo(const OverlayEntry& e, const ModelDocument& d) {
  if (d.kind != "vehicle") return e.target == d.kind;
  return e.target == "vehicle" || e.target == "vehicle:" + d.doc.path().stem().string();
}

}  // namespace

void WriteModelRecord(const StudyModel& m, OutputDir& out) {
  Layout layout;
  std::vector<const ModelDocument*> docs;  // each file once
  std::set<fs::path> seen;
  for (const ModelDocument& d : m.documents)
    if (seen.insert(fs::weakly_canonical(d.doc.path())).second) docs.push_back(&d);
  for (const ModelDocument* d : docs)
    layout.Place(d->doc.path(), d->kind == "experiment" ? "" : d->kind == "bridge" ? "bridge" : "vehicles");
  // Data files and folders the documents name (measured profiles, comparison data).
  std::vector<std::pair<fs::path, std::string>> data;
  for (const ModelDocument* d : docs)
    for (const FileReference& r : d->doc.file_references())
      if (!layout.Find(r.file)) data.emplace_back(r.file, layout.Place(r.file, "data"));

  // The overlay as applied; file paths it set point at the effective copies (from model/).
  ModelOverlay overlay = m.overlay;
  overlay.set_experiment({});
  if (overlay.description().empty())
    overlay.set_description(fmt::format("the overlay applied to {}", m.experiment.file.filename().string()));
  ModelOverlay relinked;
  relinked.set_description(overlay.description());
  for (const OverlayEntry& e : overlay.entries()) {
    OverlayEntry x = e;
    for (const ModelDocument* d : docs)
      if (AppliesTo(e, *d))
        for (const FileReference& r : d->doc.file_references())
          if (r.key_path == e.key) x.value = TomlQuote("effective/" + *layout.Find(r.file));
    if (x.unset)
      relinked.Unset(x.FullKey(), x.origin);
    else
      relinked.Set(x.FullKey(), x.value, x.origin, x.base);
  }
  {
    std::ofstream os = out.Open("model/overlay.toml");
    os << OverlayFileText(relinked, out.File("model/overlay.toml").parent_path());
  }

  for (const ModelDocument* d : docs) {
    const std::string& place = *layout.Find(d->doc.path());
    fs::copy_file(d->doc.path(), out.File("model/" + place), fs::copy_options::overwrite_existing);
    // Effective: references relative to the document's own place inside effective/.
    std::map<std::string, std::string> replace;
    const fs::path here = fs::path(place).parent_path();
    for (const FileReference& r : d->doc.file_references())
      replace[r.key_path] = fs::path(*layout.Find(r.file)).lexically_relative(here).generic_string();
    std::ofstream os = out.Open("model/effective/" + place);
    os << fmt::format("# {} with the overlay of ../overlay.toml applied; written by vbi (comments\n"
                      "# and the sources of the values: ../{}). Rerun: vbi run <effective experiment>.\n",
                      d->doc.path().filename().string(), place)
       << d->doc.ToToml(replace);
  }
  for (const auto& [source, place] : data)
    for (const char* root : {"model/", "model/effective/"}) {
      const fs::path target = out.File(std::string(root) + place);
      if (fs::is_directory(source))
        fs::copy(source, target, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      else
        fs::copy_file(source, target, fs::copy_options::overwrite_existing);
    }
}

}  // namespace vbi
