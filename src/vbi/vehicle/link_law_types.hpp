// link_law_types.hpp — the registered link-law kinds (one per law_<name>.cpp), for the
// registry in link_law.cpp.
#pragma once

#include "vbi/vehicle/link_law.hpp"

namespace vbi {

extern const LinkLawType kCoulombLawType;   // law_coulomb.cpp
extern const LinkLawType kLeafLawType;      // law_leaf.cpp
extern const LinkLawType kBumpStopLawType;  // law_bump_stop.cpp

}  // namespace vbi
