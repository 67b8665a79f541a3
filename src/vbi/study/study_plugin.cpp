#include "vbi/study/study_plugin.hpp"

namespace vbi {
namespace {
std::vector<std::unique_ptr<Study>>& Registry() {
  static std::vector<std::unique_ptr<Study>> r;
  return r;
}
}  // namespace

void RegisterStudy(std::unique_ptr<Study> s) { Registry().push_back(std::move(s)); }

const std::vector<std::unique_ptr<Study>>& Studies() { return Registry(); }

}  // namespace vbi
