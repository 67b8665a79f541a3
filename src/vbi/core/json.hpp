// json.hpp — the one way vbi writes JSON result files (diagnosis.json): nlohmann::json from
// Debian (nlohmann-json3-dev), insertion-ordered, with the figures rounded as the reports print
// them. Escaping and layout are the library's; no JSON is built from strings by hand.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace vbi {

/// A JSON value whose keys keep the order they were set in.
using Json = nlohmann::ordered_json;

/// A figure for a result file: 6 significant digits (as the reports print it); null when it
/// is not finite (a quantity that could not be computed).
Json JsonFigure(double v);

/// The text of a result file: two-space indent, a final newline.
std::string JsonText(const Json& j);

}  // namespace vbi
