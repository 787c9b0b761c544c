// The line of every value in a JSON text, so that a reader can report "FILE:LINE: message" for a
// value that parses but is wrong (a missing key, a number out of range), not only for a syntax
// error (json_error.h).
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace kosei {

// Line (1-based) of every value and key of `text`, by JSON pointer ("/keys/3/time"; "" is the
// root value). A key's entry is the line of the key itself. Empty, or holding only what precedes
// the error, when `text` is not valid JSON (report that with json_error.h instead).
std::map<std::string, int> json_value_lines(std::string_view text);

// The line of `pointer` in `lines`, or of its nearest ancestor that has one; 0 when none has.
int json_line_of(const std::map<std::string, int>& lines, std::string pointer);

}  // namespace kosei
