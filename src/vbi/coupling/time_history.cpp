// time_history.cpp — typed SI channels of a crossing's time history (time_history.hpp).
#include "vbi/coupling/time_history.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

int TimeHistory::Add(std::string stem, OutQty q) {
  VBI_CHECK(data.empty(), "time history: channels are added before the first row");
  channels.push_back({std::move(stem), q});
  return ncols() - 1;
}

int TimeHistory::Find(std::string_view stem) const {
  for (int c = 0; c < ncols(); ++c)
    if (channels[static_cast<std::size_t>(c)].stem == stem) return c;
  return -1;
}

std::vector<std::string> TimeHistory::ColumnNames(const OutputUnits& u) const {
  std::vector<std::string> out;
  out.reserve(channels.size());
  for (const Channel& c : channels) out.push_back(u.Column(c.stem, c.quantity));
  return out;
}

double TimeHistory::end_time() const {
  if (nrows() == 0 || layout.time < 0) return 0.0;
  return at(nrows() - 1, layout.time);
}

}  // namespace vbi
