#pragma once
// Where the recorded pedestrian tracks are: --data, or shared/data/pedestrians found
// by walking up from the current directory and from the executable's directory.

#include <string>

namespace gaplan::cli {

// The folder holding the pedestrian .txt files. `given` (from --data) may name that
// folder or one holding pedestrians/ (e.g. shared/data). Throws InputError when
// `given` is not a folder, or when nothing is given and nothing is found.
std::string pedestrianDataDir(const std::string& given);

// A recording named by path, or by file name (with or without ".txt") inside
// pedestrianDataDir(given). Throws InputError when it is neither.
std::string pedestrianFile(const std::string& file, const std::string& given_data);

}  // namespace gaplan::cli
