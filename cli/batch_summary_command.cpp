// kosei-cli batch-summary: one CSV row per task record under a batch's output folder
// (batch_task.h), for pandas.read_csv. Lists in a field are joined by ';' (inputs, DTW costs,
// segments), performers by '|', warnings by line breaks (the field then quoted, core/base/csv.h).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/batch_task.h"
#include "cli/commands.h"
#include "core/base/csv.h"
#include "core/base/file_io.h"
#include "core/base/json_error.h"

namespace kosei::cli {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kUsage =
    "usage: kosei-cli batch-summary OUTDIR [-o table.csv]\n"
    "  one row per task record OUTDIR/<id>/task.json, by task index (default: to stdout);\n"
    "  columns: index, id, line, command, status, error, inputs, segment_count, dtw_cost,\n"
    "  segment_durations_s, style_rms_deg, blend_sliding_cm_per_s, blend_penetration_max_cm,\n"
    "  blend_contacts, warnings, elapsed_s\n";

const CsvRow kColumns = {"index",
                         "id",
                         "line",
                         "command",
                         "status",
                         "error",
                         "inputs",
                         "segment_count",
                         "dtw_cost",
                         "segment_durations_s",
                         "style_rms_deg",
                         "blend_sliding_cm_per_s",
                         "blend_penetration_max_cm",
                         "blend_contacts",
                         "warnings",
                         "elapsed_s"};

// A JSON value as a CSV field: strings as they are, numbers as JSON writes them (exactly), null
// and absent values empty.
std::string field(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// The entries of array `v` as fields joined by `separator`.
std::string joined(const Json& v, const char* separator) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out.append(i > 0 ? separator : "").append(field(v[i]));
  return out;
}

// Per performer, the list `key` joined by ';', performers by '|'.
std::string per_performer(const Json& figures, const char* key) {
  std::string out;
  const Json& performers = figures.at("performers");
  for (size_t k = 0; k < performers.size(); ++k)
    out.append(k > 0 ? "|" : "").append(joined(performers[k].at(key), ";"));
  return out;
}

// The row of one record (throws nlohmann::json::exception on a record without its entries).
CsvRow record_row(const Json& r) {
  const Json none;
  const Json& f = r.contains("figures") ? r.at("figures") : none;
  const Json& contacts = f.contains("contacts") ? f.at("contacts") : none;
  std::string contact_count;
  if (!contacts.is_null())
    contact_count = std::to_string(contacts.at("left_contacts").get<int>() +
                                   contacts.at("right_contacts").get<int>());
  const bool ok = !f.is_null();
  return {field(r.at("index")),
          field(r.at("id")),
          field(r.at("line")),
          field(r.at("command")),
          field(r.at("status")),
          field(r.value("error", Json())),
          joined(r.at("inputs"), ";"),
          ok ? field(f.at("segment_count")) : "",
          ok ? joined(f.at("dtw_costs"), ";") : "",
          ok ? per_performer(f, "segment_durations_s") : "",
          ok ? per_performer(f, "style_rms_deg") : "",
          contacts.is_null() ? "" : field(contacts.at("sliding_cm_per_s")),
          contacts.is_null() ? "" : field(contacts.at("penetration_max_cm")),
          contact_count,
          ok ? joined(f.at("warnings"), "\n") : "",
          field(r.at("elapsed_s"))};
}

struct RecordRow {
  int index = 0;
  std::string id;
  CsvRow row;
};

// The row of the record at `path`; errors name the file (and line, for JSON syntax).
Result<RecordRow> read_record(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  try {
    const Json r = Json::parse(*text);
    return RecordRow{r.at("index").get<int>(), r.at("id").get<std::string>(), record_row(r)};
  } catch (const Json::parse_error& e) {
    return Error{path, json_line_at(*text, e.byte), json_error_message(e.what())};
  } catch (const Json::exception& e) {
    return Error{path, 0, std::string("not a batch task record: ") + json_error_message(e.what())};
  }
}

// The rows of every record under `outdir`, by task index, then id.
Result<std::vector<RecordRow>> read_records(const std::string& outdir) {
  std::vector<RecordRow> rows;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(outdir, ec)) {
    const fs::path record = entry.path() / kTaskRecordName;
    if (!entry.is_directory() || !fs::exists(record)) continue;
    auto row = read_record(record.string());
    if (!row) return row.error();
    rows.push_back(std::move(row.value()));
  }
  if (ec) return Error{outdir, 0, "cannot list folder: " + ec.message()};
  std::sort(rows.begin(), rows.end(), [](const RecordRow& a, const RecordRow& b) {
    return a.index != b.index ? a.index < b.index : a.id < b.id;
  });
  return rows;
}

}  // namespace

int run_batch_summary(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, {{"-o"}, {}}, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.size() != 1) return usage_error("batch-summary needs one OUTDIR", kUsage);
  auto rows = read_records(args->positional[0]);
  if (!rows) return fail(rows.error().what());
  std::string text = csv_row(kColumns);
  for (const RecordRow& r : *rows) text += csv_row(r.row);
  const auto out = args->value("-o");
  if (!out) {
    std::cout << text;
    return 0;
  }
  if (Status s = write_file_atomic(*out, text); !s) return fail(s.error().what());
  std::cerr << "wrote " << *out << " (" << rows->size() << " tasks)\n";
  return 0;
}

}  // namespace kosei::cli
