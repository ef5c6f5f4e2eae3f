#pragma once
// The barn suite's worlds: --data DIR (holding barn/worlds.json, or the barn folder
// itself), or data/barn/worlds.json found as the other data sets are.

#include <memory>
#include <string>
#include <vector>

#include "gaplan/suite/barn.hpp"

namespace gaplan::cli {

// Throws InputError when nothing is found or the file does not load.
std::shared_ptr<const std::vector<BarnWorld>> loadBarn(const std::string& given_data);

}  // namespace gaplan::cli
