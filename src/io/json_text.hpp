#pragma once
// nlohmann's exception texts read "[json.exception.parse_error.101] parse error at
// line 1, column 2: ..."; messages quote what follows the bracket. Private to io.

#include <string>
#include <string_view>

namespace gaplan::io_detail {

inline std::string jsonReason(std::string_view what) {
  const auto pos = what.find("] ");
  return std::string(pos == std::string_view::npos ? what : what.substr(pos + 2));
}

}  // namespace gaplan::io_detail
