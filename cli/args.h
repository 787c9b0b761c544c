// A small command-line argument parser for kosei-cli: positional arguments, `--name value`
// options and `--flag` switches, declared up front so unknown options are errors.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace kosei::cli {

struct ArgSpec {
  std::set<std::string> value_options;  // e.g. {"-o", "--mirror"}: take the next argument
  std::set<std::string> flags;          // e.g. {"--per-part"}: take no value
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> values;  // every occurrence, in order
  std::set<std::string> flags;

  bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
  // Last value given for `name`, if any.
  std::optional<std::string> value(const std::string& name) const;
};

// Parses argv-style `args` (without the program and command names). On error returns nullopt and
// sets `error` ("unknown option '--foo'", "option '-o' needs a value").
std::optional<Args> parse_args(const std::vector<std::string>& args, const ArgSpec& spec,
                               std::string& error);

// Strict number parsing for option values: the whole string must be a number.
std::optional<double> parse_double(const std::string& s);
std::optional<int> parse_int(const std::string& s);

}  // namespace kosei::cli
