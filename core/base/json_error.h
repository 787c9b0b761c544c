// Turning nlohmann::json parse errors into kosei's "FILE:LINE: message" form (shared by every
// reader of JSON files: body-map overrides, sessions).
#pragma once

#include <algorithm>
#include <string>
#include <string_view>

namespace kosei {

// 1-based line of the byte position nlohmann::json reports (the count of bytes read, the last
// one included).
inline int json_line_at(std::string_view text, size_t byte) {
  const size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

// The parser's message without its "[json.exception...] parse error at line L, column C: " head.
inline std::string json_error_message(const std::string& what) {
  std::string out = what;
  if (const size_t bracket = out.find("] "); bracket != std::string::npos)
    out = out.substr(bracket + 2);
  if (out.rfind("parse error", 0) == 0)
    if (const size_t colon = out.find(": "); colon != std::string::npos)
      out = out.substr(colon + 2);
  return out;
}

}  // namespace kosei
