#include "gaplan/version.hpp"

namespace gaplan {
std::string_view version() { return GAPLAN_VERSION; }
}  // namespace gaplan
