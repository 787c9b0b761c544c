#include "core/model/joint_names.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <unordered_map>

namespace kosei {
namespace {

// One word of a name: where it is in the name and its lower-case spelling.
struct Piece {
  size_t begin = 0;
  size_t size = 0;
  std::string lower;
};

constexpr std::string_view kEndWords[] = {"end", "nub", "tip", "top", "site"};
constexpr std::string_view kFaceWords[] = {"eye",    "eyes", "eyeball", "eyelid", "jaw",
                                           "tongue", "brow", "lip",     "lips",   "teeth",
                                           "nose",   "ear",  "cheek",   "eyebrow"};
constexpr std::string_view kFingerWords[] = {"thumb",  "index",   "middle", "mid",
                                             "ring",   "pinky",   "pinkie", "little",
                                             "finger", "fingers", "carpal", "metacarpal"};
constexpr std::string_view kToeWords[] = {"toe", "toes", "ball"};
constexpr std::string_view kWaistWords[] = {"hip", "hips", "pelvis", "waist"};
constexpr std::string_view kSpineWords[] = {"spine", "chest",  "abdomen", "torso",
                                            "back",  "lumbar", "thorax",  "belly"};
// Words that only help to split lower-case compounds ("upperarm", "lhipjoint", "toebase").
constexpr std::string_view kOtherWords[] = {
    "left",   "right",    "up",      "upper", "low",  "lower", "fore",  "arm",      "forearm",
    "leg",    "upleg",    "thigh",   "shin",  "calf", "knee",  "elbow", "shoulder", "shldr",
    "collar", "clavicle", "buttock", "joint", "base", "twist", "roll",  "heel",     "hand",
    "wrist",  "foot",     "ankle",   "head",  "neck", "bone"};

template <size_t N>
bool contains(const std::string_view (&words)[N], std::string_view w) {
  return std::find(std::begin(words), std::end(words), w) != std::end(words);
}

bool is_vocabulary(std::string_view w) {
  return contains(kEndWords, w) || contains(kFaceWords, w) || contains(kFingerWords, w) ||
         contains(kToeWords, w) || contains(kWaistWords, w) || contains(kSpineWords, w) ||
         contains(kOtherWords, w);
}

bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool is_lower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}
bool is_alnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// True when a new word starts at s[i] although s[i - 1] is alphanumeric too.
bool word_boundary(std::string_view s, size_t i) {
  const char prev = s[i - 1];
  const char cur = s[i];
  if (is_digit(prev) != is_digit(cur)) return true;
  if (is_lower(prev) && is_upper(cur)) return true;
  // "LHipJoint": the last capital of a capital run starts the next word.
  return is_upper(prev) && is_upper(cur) && i + 1 < s.size() && is_lower(s[i + 1]);
}

// Splits `lower` (one word, letters only) into vocabulary words with as few pieces as possible.
// Returns the piece lengths, or nothing when no split exists.
std::vector<size_t> split_compound(std::string_view lower) {
  const size_t n = lower.size();
  constexpr size_t kNone = static_cast<size_t>(-1);
  std::vector<size_t> pieces_to(n + 1, kNone), last(n + 1, 0);
  pieces_to[0] = 0;
  for (size_t end = 1; end <= n; ++end)
    for (size_t begin = 0; begin < end; ++begin)
      if (pieces_to[begin] != kNone && pieces_to[begin] + 1 < pieces_to[end] &&
          is_vocabulary(lower.substr(begin, end - begin))) {
        pieces_to[end] = pieces_to[begin] + 1;
        last[end] = end - begin;
      }
  if (pieces_to[n] == kNone) return {};
  std::vector<size_t> lengths;
  for (size_t end = n; end > 0; end -= last[end]) lengths.push_back(last[end]);
  std::reverse(lengths.begin(), lengths.end());
  return lengths;
}

// Appends the pieces of one word that starts at `begin` in the name.
void add_word(std::string_view word, size_t begin, std::vector<Piece>& out) {
  const std::string lower = to_lower(word);
  const bool letters = !is_digit(word[0]);
  std::vector<size_t> lengths;
  size_t prefix = 0;
  if (letters && !is_vocabulary(lower)) {
    lengths = split_compound(lower);
    // "lhand", "rthigh": a one-letter side glued to a body word.
    if (lengths.empty() && lower.size() > 1 && (lower[0] == 'l' || lower[0] == 'r')) {
      lengths = split_compound(std::string_view(lower).substr(1));
      if (!lengths.empty()) prefix = 1;
    }
  }
  if (lengths.empty()) {
    out.push_back({begin, word.size(), lower});
    return;
  }
  if (prefix > 0) out.push_back({begin, prefix, lower.substr(0, prefix)});
  size_t at = prefix;
  for (size_t len : lengths) {
    out.push_back({begin + at, len, lower.substr(at, len)});
    at += len;
  }
}

// The words of `name` after its namespace prefix (everything up to the last ':' or '|').
std::vector<Piece> split_name(std::string_view name) {
  const size_t ns = name.find_last_of(":|");
  size_t i = ns == std::string_view::npos ? 0 : ns + 1;
  std::vector<Piece> out;
  while (i < name.size()) {
    if (!is_alnum(name[i])) {
      ++i;
      continue;
    }
    const size_t begin = i++;
    while (i < name.size() && is_alnum(name[i]) && !word_boundary(name, i)) ++i;
    add_word(name.substr(begin, i - begin), begin, out);
  }
  return out;
}

Side piece_side(const Piece& p) {
  if (p.lower == "l" || p.lower == "left") return Side::Left;
  if (p.lower == "r" || p.lower == "right") return Side::Right;
  return Side::None;
}

// Index of the first piece naming a side, or -1.
int side_piece(const std::vector<Piece>& pieces) {
  for (size_t i = 0; i < pieces.size(); ++i)
    if (piece_side(pieces[i]) != Side::None) return static_cast<int>(i);
  return -1;
}

template <size_t N>
bool any_word(const std::vector<std::string>& words, const std::string_view (&set)[N]) {
  for (const std::string& w : words)
    if (contains(set, w)) return true;
  return false;
}

bool has_word(const std::vector<std::string>& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

// The kind named by the non-side words of a name; the order of the tests decides conflicts
// ("LeftHandIndex1" is a finger, "LeftToe_End" an end marker, "left_foot" a foot).
JointKind kind_of(const std::vector<std::string>& words, Side side) {
  if (any_word(words, kEndWords)) return JointKind::End;
  if (any_word(words, kFaceWords)) return JointKind::Face;
  const bool spine = any_word(words, kSpineWords);
  if (any_word(words, kFingerWords) && !spine) return JointKind::Finger;
  if (any_word(words, kToeWords)) return JointKind::Toe;
  if (has_word(words, "hand")) return JointKind::Hand;
  if (has_word(words, "wrist")) return JointKind::Wrist;
  if (has_word(words, "foot") || has_word(words, "ankle")) return JointKind::Foot;
  if (has_word(words, "head")) return JointKind::Head;
  if (has_word(words, "neck")) return JointKind::Neck;
  if (any_word(words, kWaistWords)) return side == Side::None ? JointKind::Waist : JointKind::Other;
  if (spine) return JointKind::Spine;
  return JointKind::Other;
}

// `word` ("l", "Left", "RIGHT", ...) turned to the other side in the same case style.
std::string swap_side_word(std::string_view word) {
  const std::string lower = to_lower(word);
  std::string out = lower == "l" ? "r" : lower == "r" ? "l" : lower == "left" ? "right" : "left";
  const bool all_upper = std::all_of(word.begin(), word.end(), is_upper);
  for (size_t i = 0; i < out.size(); ++i)
    if (all_upper || (i == 0 && is_upper(word[0])))
      out[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[i])));
  return out;
}

}  // namespace

JointName classify_joint_name(std::string_view name) {
  const std::vector<Piece> pieces = split_name(name);
  JointName out;
  const int s = side_piece(pieces);
  if (s >= 0) out.side = piece_side(pieces[s]);
  std::vector<std::string> words;
  for (const Piece& p : pieces)
    if (piece_side(p) == Side::None && !is_digit(p.lower[0])) words.push_back(p.lower);
  out.kind = kind_of(words, out.side);
  return out;
}

std::string mirror_joint_name(std::string_view name) {
  const std::vector<Piece> pieces = split_name(name);
  const int s = side_piece(pieces);
  if (s < 0) return {};
  const Piece& p = pieces[s];
  std::string out(name.substr(0, p.begin));
  out += swap_side_word(name.substr(p.begin, p.size));
  out += name.substr(p.begin + p.size);
  return out;
}

std::vector<int> mirror_partners_by_name(const Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  std::unordered_map<std::string, int> index;
  for (int j = 0; j < n; ++j) index.emplace(skeleton.names[j], j);
  std::vector<int> partner(n);
  for (int j = 0; j < n; ++j) {
    partner[j] = j;
    const Side side = classify_joint_name(skeleton.names[j]).side;
    if (side == Side::None) continue;
    const auto it = index.find(mirror_joint_name(skeleton.names[j]));
    if (it == index.end() || it->second == j) continue;
    const Side other = classify_joint_name(skeleton.names[it->second]).side;
    if (other != Side::None && other != side) partner[j] = it->second;
  }
  make_partners_consistent(skeleton, partner);
  return partner;
}

void make_partners_consistent(const Skeleton& skeleton, std::vector<int>& partner) {
  const int n = skeleton.joint_count();
  partner.resize(static_cast<size_t>(n), -1);
  for (int j = 0; j < n; ++j)
    if (partner[j] < 0 || partner[j] >= n) partner[j] = j;
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < n; ++j) {
      const int p = partner[j];
      if (p == j) continue;
      const int pj = skeleton.parents[j];
      const int pp = skeleton.parents[p];
      if (partner[p] == j && pj >= 0 && pp >= 0 && partner[pj] == pp) continue;
      if (partner[p] == j) partner[p] = p;
      partner[j] = j;
      changed = true;
    }
  }
}

}  // namespace kosei
