// BVH text -> BvhFile: the hierarchy, the channel layout and the raw channel values.
//
// Decisions on malformed or unusual input (each is an error "NAME:LINE: message" unless noted):
// * Keywords (HIERARCHY, ROOT, JOINT, End Site, OFFSET, CHANNELS, MOTION, Frames:, Frame Time:)
//   and channel names are matched case-insensitively. A UTF-8 byte order mark, CRLF, lone CR,
//   tabs and numbers in scientific notation (and with a leading '+') are accepted.
// * Tokens quoted in messages show bytes outside printable ASCII as \xNN.
// * A joint name is the rest of its line up to '{' (names may contain spaces and colons).
// * OFFSET needs exactly 3 numbers on its line; CHANNELS a count from 0 to 6 followed by exactly
//   that many distinct channel names on its line. Unknown channel names are errors. Every joint
//   and End Site needs one OFFSET; CHANNELS is optional (no channels). A joint has at most one
//   End Site. A file whose joints have no channels at all is an error.
// * One ROOT only. Joint names must be unique. At most 10,000 joints, nested at most 1,024 deep.
// * Unbalanced braces, an empty file, binary garbage and a missing MOTION section are errors.
// * "Frames:" must be an integer from 1 to 2^31-1 and "Frame Time:" a finite positive number.
// * Frame data: one frame per line, exactly channel_count numbers each; blank lines are skipped.
//   Fewer or more numbers on a line, NaN or infinite values, fewer frames than declared and
//   more frames than declared are errors.
// * The declared frame count is never used to allocate more than the remaining text can hold
//   (each number takes at least two bytes), so a lying header cannot exhaust memory.
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/formats/bvh.h"

namespace kosei {
namespace {

constexpr int kMaxDepth = 1024;
constexpr int kMaxJoints = 10000;
constexpr int kMaxJointChannels = 6;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
bool is_brace(char c) {
  return c == '{' || c == '}';
}

// Line numbers saturate instead of overflowing on absurdly long inputs.
int next_line(int line) {
  return line < std::numeric_limits<int>::max() ? line + 1 : line;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// A token for an error message: quoted, at most 40 bytes, other bytes than printable ASCII as \xNN.
std::string quote(std::string_view token) {
  if (token.empty()) return "end of file";
  std::string out = "'";
  for (size_t i = 0; i < token.size() && i < 40; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += {'\\', 'x', kHex[c >> 4], kHex[c & 15]};
    }
  }
  return out + (token.size() > 40 ? "...'" : "'");
}

// Parses a whole token as a finite double (a leading '+' is allowed).
bool parse_double(std::string_view s, double& value) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(value);
}

bool parse_int(std::string_view s, long long& value) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_channel(std::string_view s, Channel& c) {
  for (int i = 0; i < 6; ++i) {
    if (iequals(s, channel_name(static_cast<Channel>(i)))) {
      c = static_cast<Channel>(i);
      return true;
    }
  }
  return false;
}

// Splits text into whitespace-separated tokens ('{' and '}' are tokens of their own) and keeps
// the current line number. Line ends are LF, CRLF or a lone CR.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  }

  int line() const { return line_; }
  size_t pos() const { return pos_; }
  std::string_view text() const { return text_; }

  // The next token (empty at the end of the text); token_line() is its line.
  // At the end, token_line() stays on the line of the last token, where the text stops.
  std::string_view next() {
    skip_space();
    const size_t start = pos_;
    if (pos_ == text_.size()) return {};
    token_line_ = line_;
    if (pos_ < text_.size() && is_brace(text_[pos_])) return text_.substr(pos_++, 1);
    while (pos_ < text_.size() && !is_space(text_[pos_]) && !is_brace(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  int token_line() const { return token_line_; }

  // True when only blanks remain before the end of the current line (or of the text).
  bool at_line_end() {
    while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
    return pos_ == text_.size() || text_[pos_] == '\n' || text_[pos_] == '\r';
  }
  // True when the next thing on this line is a brace.
  bool at_brace() { return !at_line_end() && is_brace(text_[pos_]); }

  // The rest of the current line up to a '{' (not consumed), without surrounding blanks.
  std::string_view rest_of_line() {
    at_line_end();
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r' && text_[pos_] != '{')
      ++pos_;
    size_t stop = pos_;
    while (stop > start && is_blank(text_[stop - 1])) --stop;
    return text_.substr(start, stop - start);
  }

  // Consumes one line end if only blanks remain on the line; false otherwise.
  bool finish_line() {
    if (!at_line_end()) return false;
    if (pos_ < text_.size()) consume_line_end();
    return true;
  }

 private:
  void consume_line_end() {
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    line_ = next_line(line_);
  }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n' || text_[pos_] == '\r')
        consume_line_end();
      else
        ++pos_;
    }
  }

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

// One open '{' ... '}' block: a joint, or the End Site of `joint`.
struct Block {
  int joint = 0;
  bool end_site = false;
  int line = 0;  // line of the ROOT / JOINT / End Site keyword
  bool has_offset = false;
  bool has_channels = false;
};

class HierarchyParser {
 public:
  HierarchyParser(Lexer& lex, const std::string& name, BvhFile& out)
      : lex_(lex), name_(name), out_(out) {}

  // Parses from HIERARCHY to the root's closing brace.
  Status run() {
    std::string_view t = lex_.next();
    if (t.empty()) return Error{name_, 1, "file is empty"};
    if (!iequals(t, "HIERARCHY"))
      return fail("expected HIERARCHY at the start of the file, found " + quote(t));
    t = lex_.next();
    if (!iequals(t, "ROOT")) return fail("expected ROOT after HIERARCHY, found " + quote(t));
    if (Status s = open_joint(-1); !s) return s;
    while (!stack_.empty())
      if (Status s = block_item(); !s) return s;
    return Ok{};
  }

 private:
  Error fail(std::string message) const { return fail_at(lex_.token_line(), std::move(message)); }
  Error fail_at(int line, std::string message) const {
    return Error{name_, line, std::move(message)};
  }
  std::string joint_name(const Block& b) const {
    return (b.end_site ? "End Site of '" : "joint '") + out_.skeleton.names[b.joint] + "'";
  }

  // After ROOT or JOINT: the name, '{', and a new open block.
  Status open_joint(int parent) {
    const int line = lex_.token_line();
    const char* keyword = parent < 0 ? "ROOT" : "JOINT";
    if (out_.skeleton.joint_count() >= kMaxJoints)
      return fail("more than " + std::to_string(kMaxJoints) + " joints");
    if (static_cast<int>(stack_.size()) >= kMaxDepth)
      return fail("joints are nested more than " + std::to_string(kMaxDepth) + " levels deep");
    std::string name(lex_.rest_of_line());
    if (name.empty()) return fail(std::string("expected a joint name after ") + keyword);
    if (const auto [it, fresh] = first_line_.emplace(name, line); !fresh)
      return fail("joint name " + quote(name) + " is used twice (first on line " +
                  std::to_string(it->second) + ")");
    if (Status s = expect_open_brace(keyword); !s) return s;
    const int joint = out_.skeleton.add_joint(std::move(name), parent, Vec3::Zero(), {});
    stack_.push_back(Block{joint, false, line});
    return Ok{};
  }

  Status expect_open_brace(const char* after) {
    const std::string_view t = lex_.next();
    if (t != "{") return fail(std::string("expected '{' after ") + after + ", found " + quote(t));
    return Ok{};
  }

  // One item inside the innermost open block.
  Status block_item() {
    Block& b = stack_.back();
    const std::string_view t = lex_.next();
    if (iequals(t, "OFFSET")) return offset(b);
    if (t == "}") return close(b);
    if (t.empty() || iequals(t, "MOTION"))
      return fail("missing '}' for " + joint_name(b) + " opened on line " + std::to_string(b.line));
    if (b.end_site) return fail("unexpected " + quote(t) + " in " + joint_name(b));
    if (iequals(t, "CHANNELS")) return channels(b);
    if (iequals(t, "JOINT")) return open_joint(b.joint);
    if (iequals(t, "End")) return open_end_site(b.joint);
    if (iequals(t, "ROOT")) return fail("ROOT inside " + joint_name(b) + " (one ROOT only)");
    return fail("unexpected " + quote(t) + " in " + joint_name(b));
  }

  Status open_end_site(int joint) {
    const int line = lex_.token_line();
    const std::string_view t = lex_.next();
    if (!iequals(t, "Site")) return fail("expected 'Site' after 'End', found " + quote(t));
    if (out_.skeleton.end_sites[joint])
      return fail("joint " + quote(out_.skeleton.names[joint]) + " has more than one End Site");
    if (Status s = expect_open_brace("End Site"); !s) return s;
    out_.skeleton.end_sites[joint] = Vec3::Zero();
    stack_.push_back(Block{joint, true, line});
    return Ok{};
  }

  Status close(const Block& b) {
    if (!b.has_offset) return fail_at(b.line, joint_name(b) + " has no OFFSET");
    stack_.pop_back();
    return Ok{};
  }

  Status offset(Block& b) {
    if (b.has_offset) return fail("second OFFSET in " + joint_name(b));
    Vec3 v = Vec3::Zero();
    int found = 0;
    while (!lex_.at_line_end() && !lex_.at_brace()) {
      const std::string_view t = lex_.next();
      double value = 0.0;
      if (!parse_double(t, value)) return fail("expected a number after OFFSET, found " + quote(t));
      if (found < 3) v[found] = value;
      ++found;
    }
    if (found != 3) return fail("expected 3 numbers after OFFSET, found " + std::to_string(found));
    b.has_offset = true;
    if (b.end_site)
      out_.skeleton.end_sites[b.joint] = v;
    else
      out_.skeleton.offsets[b.joint] = v;
    return Ok{};
  }

  Status channels(Block& b) {
    if (b.has_channels) return fail("second CHANNELS in " + joint_name(b));
    const std::string_view count_token = lex_.at_line_end() ? std::string_view() : lex_.next();
    long long count = -1;
    if (!parse_int(count_token, count) || count < 0 || count > kMaxJointChannels)
      return fail("expected a channel count from 0 to 6 after CHANNELS, found " +
                  (count_token.empty() ? std::string("end of line") : quote(count_token)));
    std::vector<Channel>& layout = out_.skeleton.channels[b.joint];
    while (!lex_.at_line_end() && !lex_.at_brace()) {
      const std::string_view t = lex_.next();
      Channel c{};
      if (!parse_channel(t, c)) return fail("unknown channel " + quote(t));
      for (Channel seen : layout)
        if (seen == c) return fail("channel " + quote(t) + " is listed twice");
      layout.push_back(c);
    }
    if (static_cast<long long>(layout.size()) != count)
      return fail("CHANNELS declares " + std::to_string(count) + " channels but lists " +
                  std::to_string(layout.size()));
    b.has_channels = true;
    out_.channel_count += static_cast<int>(count);
    return Ok{};
  }

  Lexer& lex_;
  const std::string& name_;
  BvhFile& out_;
  std::vector<Block> stack_;
  std::unordered_map<std::string, int> first_line_;
};

// Reads "WORD:" (or "WORD :") and returns false when the next token is something else.
bool take_label(Lexer& lex, std::string_view word, std::string_view& found) {
  found = lex.next();
  if (found.size() == word.size() + 1 && found.back() == ':')
    return iequals(found.substr(0, word.size()), word);
  if (!iequals(found, word) || lex.at_line_end()) return false;
  found = lex.next();
  return found == ":";
}

// MOTION, "Frames: N" and "Frame Time: T", up to the start of the first frame line.
Status parse_motion_header(Lexer& lex, const std::string& name, BvhFile& out, int& frames_line) {
  std::string_view t = lex.next();
  if (t.empty()) return Error{name, lex.token_line(), "missing MOTION section"};
  if (iequals(t, "ROOT")) return Error{name, lex.token_line(), "more than one ROOT"};
  if (!iequals(t, "MOTION"))
    return Error{name, lex.token_line(), "expected MOTION after the hierarchy, found " + quote(t)};
  if (!take_label(lex, "Frames", t))
    return Error{name, lex.token_line(), "expected 'Frames:' after MOTION, found " + quote(t)};
  frames_line = lex.token_line();
  t = lex.at_line_end() ? std::string_view() : lex.next();
  long long frames = 0;
  if (!parse_int(t, frames) || frames < 1 || frames > std::numeric_limits<int>::max())
    return Error{name, frames_line,
                 "expected a frame count from 1 to 2147483647 after 'Frames:', found " +
                     (t.empty() ? std::string("end of line") : quote(t))};
  out.frame_count = static_cast<int>(frames);
  const bool frame_word = iequals(lex.next(), "Frame");
  if (!frame_word || !take_label(lex, "Time", t))
    return Error{name, lex.token_line(), "expected 'Frame Time:' after 'Frames:'"};
  const int time_line = lex.token_line();
  t = lex.at_line_end() ? std::string_view() : lex.next();
  if (!parse_double(t, out.frame_time) || out.frame_time <= 0.0)
    return Error{name, time_line,
                 "expected a positive frame time after 'Frame Time:', found " +
                     (t.empty() ? std::string("end of line") : quote(t))};
  if (!lex.finish_line())
    return Error{name, time_line, "unexpected " + quote(lex.next()) + " after the frame time"};
  return Ok{};
}

// The frame data: the hot loop of the reader. Works on raw pointers, one line per frame, and
// parses numbers in place with std::from_chars (no per-number allocation).
class FrameParser {
 public:
  FrameParser(const Lexer& lex, const std::string& name, BvhFile& out, int frames_line)
      : p_(lex.text().data() + lex.pos()),
        end_(lex.text().data() + lex.text().size()),
        line_(lex.line()),
        name_(name),
        out_(out),
        frames_line_(frames_line) {}

  Status run() {
    const size_t columns = static_cast<size_t>(out_.channel_count);
    // Bounded by what the remaining text can hold: a number and its separator take >= 2 bytes.
    const size_t room = static_cast<size_t>(end_ - p_) / 2 + 1;
    out_.values.reserve(std::min(room, columns * static_cast<size_t>(out_.frame_count)));
    int frames = 0;
    while (p_ < end_) {
      int count = 0;
      if (Status s = parse_line(frames, count); !s) return s;
      if (count > 0) ++frames;
      line_ = next_line(line_);
    }
    if (frames < out_.frame_count)
      return Error{name_, frames_line_,
                   "'Frames:' declares " + std::to_string(out_.frame_count) +
                       " frames, but the file has " + std::to_string(frames)};
    return Ok{};
  }

 private:
  // Parses one line (up to and including its line end) and sets `count` to its numbers.
  Status parse_line(int frames, int& count) {
    while (p_ < end_) {
      while (p_ < end_ && is_blank(*p_)) ++p_;
      if (p_ == end_) break;
      if (*p_ == '\n' || *p_ == '\r') {
        skip_line_end();
        break;
      }
      if (count == 0 && frames == out_.frame_count)
        return fail("more frames than the " + std::to_string(out_.frame_count) +
                    " declared by 'Frames:'");
      if (count == out_.channel_count) return too_many(frames, count);
      if (Status s = parse_number(); !s) return s;
      ++count;
    }
    if (count != 0 && count != out_.channel_count) return wrong_count(frames, count);
    return Ok{};
  }

  Status parse_number() {
    const char* start = p_;
    if (*p_ == '+') ++p_;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(p_, end_, v);
    const bool signs = *start == '+' && p_ < end_ && *p_ == '-';
    p_ = ptr;
    if (ec == std::errc::result_out_of_range) {
      p_ = start;
      return fail("value out of range " + quote(token()));
    }
    if (ec != std::errc() || (p_ < end_ && !is_space(*p_)) || signs) {
      p_ = start;
      return fail("expected a number, found " + quote(token()));
    }
    if (!std::isfinite(v)) {
      p_ = start;
      return fail("non-finite value " + quote(token()));
    }
    out_.values.push_back(v);
    return Ok{};
  }

  // Counts the remaining numbers on the line for the error message.
  Status too_many(int frames, int count) {
    while (p_ < end_ && *p_ != '\n' && *p_ != '\r') {
      while (p_ < end_ && is_blank(*p_)) ++p_;
      if (p_ == end_ || *p_ == '\n' || *p_ == '\r') break;
      token();
      ++count;
    }
    return wrong_count(frames, count);
  }
  Status wrong_count(int frames, int count) {
    return fail("frame " + std::to_string(frames + 1) + " has " + std::to_string(count) +
                " numbers, expected " + std::to_string(out_.channel_count));
  }

  // Consumes and returns the token at p_.
  std::string_view token() {
    const char* start = p_;
    while (p_ < end_ && !is_space(*p_)) ++p_;
    return {start, static_cast<size_t>(p_ - start)};
  }
  void skip_line_end() {
    if (*p_ == '\r' && p_ + 1 < end_ && p_[1] == '\n') ++p_;
    ++p_;
  }
  Error fail(std::string message) const { return Error{name_, line_, std::move(message)}; }

  const char* p_;
  const char* end_;
  int line_;
  const std::string& name_;
  BvhFile& out_;
  int frames_line_;
};

}  // namespace

Result<BvhFile> parse_bvh_text(std::string_view text, const std::string& name) {
  BvhFile out;
  Lexer lex(text);
  if (Status s = HierarchyParser(lex, name, out).run(); !s) return s.error();
  if (out.channel_count == 0)
    return Error{name, lex.token_line(), "no joint has channels; there is nothing to animate"};
  int frames_line = 0;
  if (Status s = parse_motion_header(lex, name, out, frames_line); !s) return s.error();
  if (Status s = FrameParser(lex, name, out, frames_line).run(); !s) return s.error();
  return out;
}

}  // namespace kosei
