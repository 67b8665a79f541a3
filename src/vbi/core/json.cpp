#include "vbi/core/json.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace vbi {

Json JsonFigure(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::strtod(fmt::format("{:.6g}", v).c_str(), nullptr);
}

std::string JsonText(const Json& j) {
  // (invalid UTF-8 in a text, e.g. a message quoting a file's bytes, is replaced, not thrown)
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace vbi
