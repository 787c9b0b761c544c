// File access used by every reader and writer. Outputs are written to a temporary file in the
// destination folder and renamed over the target, so a failed write never leaves a half-written
// or lost file.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace kosei {

// Reads a whole file. Errors: "PATH: cannot open file: <reason>", "PATH: is a directory", and
// "PATH: file is larger than N bytes" beyond `max_bytes`.
Result<std::string> read_text_file(const std::string& path, size_t max_bytes = size_t{1} << 32);

// Writes `content` to `path` atomically (temporary file + rename). Never leaves `path` partially
// written; on failure the previous contents of `path`, if any, are untouched.
Status write_file_atomic(const std::string& path, std::string_view content);

// True when `a` and `b` name the same existing file (used to refuse writing over an input).
bool same_file(const std::string& a, const std::string& b);

}  // namespace kosei
