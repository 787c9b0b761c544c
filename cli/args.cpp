#include "cli/args.h"

#include <charconv>

namespace kosei::cli {

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::optional<Args> parse_args(const std::vector<std::string>& args, const ArgSpec& spec,
                               std::string& error) {
  Args out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool looks_like_option = a.size() > 1 && a[0] == '-' && !parse_double(a).has_value();
    if (!looks_like_option) {
      out.positional.push_back(a);
    } else if (spec.value_options.count(a)) {
      if (i + 1 >= args.size()) {
        error = "option '" + a + "' needs a value";
        return std::nullopt;
      }
      out.values[a].push_back(args[++i]);
    } else if (spec.flags.count(a)) {
      out.flags.insert(a);
    } else {
      error = "unknown option '" + a + "'";
      return std::nullopt;
    }
  }
  return out;
}

std::optional<double> parse_double(const std::string& s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || s.empty()) return std::nullopt;
  return v;
}

std::optional<int> parse_int(const std::string& s) {
  int v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || s.empty()) return std::nullopt;
  return v;
}

}  // namespace kosei::cli
