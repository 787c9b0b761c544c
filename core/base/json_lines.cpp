#include "core/base/json_lines.h"

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/base/json_error.h"

namespace kosei {
namespace {

using Json = nlohmann::json;

// An input iterator over the text that records how far the parser has read, so that a SAX pass
// knows the byte position of every event.
class CountingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* at, const char* begin, size_t* furthest)
      : at_(at), begin_(begin), furthest_(furthest) {}
  reference operator*() const { return *at_; }
  CountingIterator& operator++() {
    ++at_;
    *furthest_ = std::max(*furthest_, static_cast<size_t>(at_ - begin_));
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const CountingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  const char* begin_;
  size_t* furthest_;
};

// Records the line of every value and key by JSON pointer.
class LineRecorder : public nlohmann::json_sax<Json> {
 public:
  LineRecorder(std::string_view text, const size_t* furthest) : text_(text), furthest_(furthest) {}

  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t) override { return scalar(); }
  bool number_unsigned(number_unsigned_t) override { return scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool string(string_t&) override { return scalar(); }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    record();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

  std::map<std::string, int> lines;

 private:
  struct Level {
    bool array = false;
    int index = 0;
    std::string key;
  };
  std::string pointer() const {
    std::string p;
    for (const Level& l : stack_) p += "/" + (l.array ? std::to_string(l.index) : l.key);
    return p;
  }
  void record() { lines[pointer()] = json_line_at(text_, *furthest_); }
  void next() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
  }
  bool scalar() {
    record();
    next();
    return true;
  }
  bool open(bool array) {
    record();
    stack_.push_back({array, 0, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    next();
    return true;
  }

  std::string_view text_;
  const size_t* furthest_;
  std::vector<Level> stack_;
};

}  // namespace

std::map<std::string, int> json_value_lines(std::string_view text) {
  size_t furthest = 0;
  const CountingIterator first(text.data(), text.data(), &furthest);
  const CountingIterator last(text.data() + text.size(), text.data(), &furthest);
  LineRecorder recorder(text, &furthest);
  Json::sax_parse(first, last, &recorder);
  return std::move(recorder.lines);
}

int json_line_of(const std::map<std::string, int>& lines, std::string pointer) {
  for (;;) {
    if (const auto it = lines.find(pointer); it != lines.end()) return it->second;
    if (pointer.empty()) return 0;
    const size_t slash = pointer.rfind('/');
    pointer.resize(slash == std::string::npos ? 0 : slash);
  }
}

}  // namespace kosei
