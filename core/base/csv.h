// Comma-separated tables as RFC 4180 writes them and pandas.read_csv reads them: a field with a
// comma, a double quote, a line break or leading/trailing spaces is quoted, and a quote inside a
// quoted field is doubled. Rows end with "\n"; line breaks inside quoted fields are kept as given.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace kosei {

using CsvRow = std::vector<std::string>;

// `field` as one CSV field: as it is when nothing needs quoting, otherwise in double quotes with
// every quote doubled.
std::string csv_field(std::string_view field);

// The fields of `row`, each csv_field(), joined by commas, then "\n".
std::string csv_row(const CsvRow& row);

// Reads CSV `text` (of the file `path`, named in errors) into rows: quoted fields may hold commas,
// doubled quotes and line breaks; "\r\n" ends a row as "\n" does; a final row without a line
// break counts. Errors ("PATH:LINE: ..."): a quote inside an unquoted field, text after a closing
// quote, a quoted field that never closes.
Result<std::vector<CsvRow>> parse_csv(std::string_view text, const std::string& path);

}  // namespace kosei
