#include "core/base/csv.h"

namespace kosei {

namespace {

bool needs_quotes(std::string_view field) {
  if (field.find_first_of(",\"\r\n") != std::string_view::npos) return true;
  return !field.empty() && (field.front() == ' ' || field.back() == ' ');
}

// Reading state: the rows so far, the row and field being read, and the line (for errors).
struct CsvReader {
  CsvReader(std::string_view t, const std::string& p) : text(t), path(p) {}

  std::string_view text;
  const std::string& path;
  size_t pos = 0;
  int line = 1;
  std::vector<CsvRow> rows;
  CsvRow row;

  Error error(const std::string& message) const { return Error{path, line, message}; }

  // Reads a quoted field starting after its opening quote into `out`; false at an unclosed quote.
  bool quoted_field(std::string& out) {
    while (pos < text.size()) {
      const char c = text[pos++];
      if (c == '"') {
        if (pos < text.size() && text[pos] == '"') {
          out.push_back('"');
          ++pos;
          continue;
        }
        return true;
      }
      if (c == '\n') ++line;
      out.push_back(c);
    }
    return false;
  }
};

}  // namespace

std::string csv_field(std::string_view field) {
  if (!needs_quotes(field)) return std::string(field);
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  return out.append("\"");
}

std::string csv_row(const CsvRow& row) {
  std::string out;
  for (size_t i = 0; i < row.size(); ++i) {
    if (i > 0) out.push_back(',');
    out.append(csv_field(row[i]));
  }
  return out.append("\n");
}

Result<std::vector<CsvRow>> parse_csv(std::string_view text, const std::string& path) {
  CsvReader r{text, path};
  std::string field;
  bool quoted = false;  // the current field was quoted (and has been closed)
  while (r.pos < text.size()) {
    const char c = text[r.pos++];
    if (c == ',' || c == '\n' || (c == '\r' && r.pos < text.size() && text[r.pos] == '\n')) {
      r.row.push_back(std::move(field));
      field.clear();
      quoted = false;
      if (c == ',') continue;
      if (c == '\r') ++r.pos;
      r.rows.push_back(std::move(r.row));
      r.row.clear();
      ++r.line;
    } else if (quoted) {
      return r.error("text after the closing quote of a field");
    } else if (c == '"') {
      if (!field.empty()) return r.error("a quote inside an unquoted field");
      const int start = r.line;
      if (!r.quoted_field(field)) return Error{path, start, "a quoted field that never closes"};
      quoted = true;
    } else {
      field.push_back(c);
    }
  }
  if (quoted || !field.empty() || !r.row.empty()) {
    r.row.push_back(std::move(field));
    r.rows.push_back(std::move(r.row));
  }
  return std::move(r.rows);
}

}  // namespace kosei
