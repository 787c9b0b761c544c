// A minimal XML parser for tests of the documents kosei writes (SVG figures): elements,
// attributes, character data and the predefined and numeric entities; no DTD, comments, CDATA
// or processing instructions other than the XML declaration. Strict: unbalanced or mismatched
// tags, unquoted or duplicate attributes, a raw '<' or '&' outside markup and entities, unknown
// entities and text after the root are errors.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kosei::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // values with entities decoded
  std::string text;                               // character data directly inside, decoded
  std::vector<XmlElement> children;

  std::string attribute(const std::string& key) const {
    auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
  // True when `cls` is one of the space-separated words of the class attribute.
  bool has_class(const std::string& cls) const {
    const std::string all = " " + attribute("class") + " ";
    return all.find(" " + cls + " ") != std::string::npos;
  }
  // Every element below this one (not itself), depth first, for which `pred` holds.
  std::vector<const XmlElement*> find_all(
      const std::function<bool(const XmlElement&)>& pred) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children) {
      if (pred(c)) out.push_back(&c);
      for (const XmlElement* d : c.find_all(pred)) out.push_back(d);
    }
    return out;
  }
  std::vector<const XmlElement*> with_class(const std::string& cls) const {
    return find_all([&cls](const XmlElement& e) { return e.has_class(cls); });
  }
  const XmlElement* with_id(const std::string& id) const {
    auto found = find_all([&id](const XmlElement& e) { return e.attribute("id") == id; });
    return found.empty() ? nullptr : found.front();
  }
};

class XmlParser {
 public:
  // Keeps its own copy of `text` (callers may pass a temporary).
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  // The root element, or nullopt with error() describing the first problem.
  std::optional<XmlElement> parse() {
    skip_space();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      const size_t end = s_.find("?>", i_);
      if (end == std::string::npos) return fail("unterminated XML declaration");
      i_ = end + 2;
    }
    skip_space();
    XmlElement root;
    if (!element(root)) return std::nullopt;
    skip_space();
    if (i_ != s_.size()) return fail("content after the root element");
    return root;
  }
  const std::string& error() const { return error_; }

 private:
  std::nullopt_t fail(const std::string& message) {
    if (error_.empty()) error_ = message + " at offset " + std::to_string(i_);
    return std::nullopt;
  }
  bool failed(const std::string& message) {
    fail(message);
    return false;
  }
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r'))
      ++i_;
  }
  static bool name_char(char c, bool first) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
    return letter || (!first && ((c >= '0' && c <= '9') || c == '-' || c == '.'));
  }
  bool name(std::string& out) {
    const size_t start = i_;
    while (i_ < s_.size() && name_char(s_[i_], i_ == start)) ++i_;
    out = s_.substr(start, i_ - start);
    return !out.empty() || failed("expected a name");
  }
  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  // An entity at s_[i_] == '&', decoded into `out`.
  bool entity(std::string& out) {
    const size_t end = s_.find(';', i_);
    if (end == std::string::npos || end - i_ > 12) return failed("unterminated entity");
    const std::string e = s_.substr(i_ + 1, end - i_ - 1);
    static const std::map<std::string, char> named = {
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    if (auto it = named.find(e); it != named.end()) {
      out += it->second;
    } else if (e.size() > 1 && e[0] == '#') {
      const bool hex = e[1] == 'x';
      const std::string digits = e.substr(hex ? 2 : 1);
      if (digits.empty() || digits.find_first_not_of(hex ? "0123456789abcdefABCDEF"
                                                         : "0123456789") != std::string::npos)
        return failed("bad character reference &" + e + ";");
      append_utf8(out, static_cast<std::uint32_t>(std::stoul(digits, nullptr, hex ? 16 : 10)));
    } else {
      return failed("unknown entity &" + e + ";");
    }
    i_ = end + 1;
    return true;
  }
  bool attributes(XmlElement& e) {
    while (true) {
      const size_t before = i_;
      skip_space();
      if (i_ >= s_.size()) return failed("unterminated tag");
      if (s_[i_] == '>' || s_[i_] == '/') return true;
      if (i_ == before) return failed("expected a space before an attribute");
      std::string key, value;
      if (!name(key)) return false;
      if (s_.compare(i_, 2, "=\"") != 0) return failed("attribute " + key + " without =\"");
      i_ += 2;
      while (i_ < s_.size() && s_[i_] != '"') {
        if (s_[i_] == '<') return failed("raw '<' in attribute " + key);
        if (s_[i_] == '&') {
          if (!entity(value)) return false;
        } else {
          value += s_[i_++];
        }
      }
      if (i_ >= s_.size()) return failed("unterminated attribute " + key);
      ++i_;
      if (!e.attributes.emplace(key, value).second) return failed("duplicate attribute " + key);
    }
  }
  bool element(XmlElement& e) {
    if (i_ >= s_.size() || s_[i_] != '<') return failed("expected '<'");
    ++i_;
    if (!name(e.name) || !attributes(e)) return false;
    if (s_[i_] == '/') {
      if (s_.compare(i_, 2, "/>") != 0) return failed("expected '/>'");
      i_ += 2;
      return true;
    }
    ++i_;  // '>'
    while (true) {
      if (i_ >= s_.size()) return failed("unclosed element <" + e.name + ">");
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        std::string closing;
        if (!name(closing)) return false;
        if (closing != e.name) return failed("</" + closing + "> closes <" + e.name + ">");
        skip_space();
        if (i_ >= s_.size() || s_[i_] != '>') return failed("expected '>'");
        ++i_;
        return true;
      }
      if (s_[i_] == '<') {
        e.children.emplace_back();
        if (!element(e.children.back())) return false;
      } else if (s_[i_] == '&') {
        if (!entity(e.text)) return false;
      } else {
        e.text += s_[i_++];
      }
    }
  }

  const std::string s_;
  size_t i_ = 0;
  std::string error_;
};

}  // namespace kosei::testing
