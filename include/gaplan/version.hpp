#pragma once
#include <string_view>

namespace gaplan {
// The library's version, "MAJOR.MINOR.PATCH".
std::string_view version();
}  // namespace gaplan
