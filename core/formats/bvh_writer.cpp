// Motion -> BVH text, in each joint's channel layout, with Euler angles continuous over time.
//
// Layout: LF line ends, one tab per nesting level, joints written depth-first (children in
// increasing index), so the channel columns follow that order even when the Motion's joint
// indices are not in pre-order. Numbers are written with std::to_chars: with precision 17 (the
// default) the shortest text that reads back as the same double, otherwise `precision`
// significant digits.
#include <algorithm>
#include <charconv>

#include "core/base/euler.h"
#include "core/base/file_io.h"
#include "core/formats/bvh.h"

namespace kosei {
namespace {

void append_number(std::string& out, double v, int precision) {
  char buffer[64];
  const auto result = precision >= 17
                          ? std::to_chars(buffer, buffer + sizeof buffer, v)
                          : std::to_chars(buffer, buffer + sizeof buffer, v,
                                          std::chars_format::general, std::max(precision, 1));
  out.append(buffer, result.ptr);
}

void append_vec(std::string& out, const Vec3& v, int precision) {
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    append_number(out, v[i], precision);
  }
}

class HierarchyWriter {
 public:
  HierarchyWriter(const Skeleton& s, int precision, std::string& out)
      : s_(s), precision_(precision), out_(out), children_(s.children()) {}

  // Writes HIERARCHY ... and returns the joints in the order they were written.
  std::vector<int> run() {
    out_ += "HIERARCHY\n";
    struct Open {
      int joint;
      size_t next_child;
    };
    std::vector<Open> stack;
    open(0, 0);
    stack.push_back({0, 0});
    while (!stack.empty()) {
      Open& top = stack.back();
      const int depth = static_cast<int>(stack.size()) - 1;
      if (top.next_child < children_[top.joint].size()) {
        const int child = children_[top.joint][top.next_child++];
        open(child, depth + 1);
        stack.push_back({child, 0});
      } else {
        close(top.joint, depth);
        stack.pop_back();
      }
    }
    return std::move(order_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<size_t>(depth), '\t'); }

  void open(int j, int depth) {
    order_.push_back(j);
    indent(depth);
    out_ += (j == 0 ? "ROOT " : "JOINT ") + s_.names[j] + "\n";
    indent(depth);
    out_ += "{\n";
    indent(depth + 1);
    out_ += "OFFSET";
    append_vec(out_, s_.offsets[j], precision_);
    out_ += '\n';
    indent(depth + 1);
    out_ += "CHANNELS " + std::to_string(s_.channels[j].size());
    for (Channel c : s_.channels[j]) out_ += std::string(" ") + channel_name(c);
    out_ += '\n';
  }

  void close(int j, int depth) {
    if (const auto& site = s_.end_sites[j]) {
      indent(depth + 1);
      out_ += "End Site\n";
      indent(depth + 1);
      out_ += "{\n";
      indent(depth + 2);
      out_ += "OFFSET";
      append_vec(out_, *site, precision_);
      out_ += '\n';
      indent(depth + 1);
      out_ += "}\n";
    }
    indent(depth);
    out_ += "}\n";
  }

  const Skeleton& s_;
  int precision_;
  std::string& out_;
  std::vector<std::vector<int>> children_;
  std::vector<int> order_;
};

// The distinct rotation axes of one joint's layout in file order, and for each channel its slot
// among them (-1 for position channels and for a repeated axis, which is written as 0).
struct RotationAxes {
  EulerAxes axes{};
  int count = 0;
  std::vector<int> slot;
};

RotationAxes rotation_axes(const std::vector<Channel>& layout) {
  RotationAxes r;
  for (Channel c : layout) {
    int slot = -1;
    if (channel_is_rotation(c) && std::find(r.axes.begin(), r.axes.begin() + r.count,
                                            channel_axis(c)) == r.axes.begin() + r.count) {
      slot = r.count++;
      r.axes[slot] = channel_axis(c);
    }
    r.slot.push_back(slot);
  }
  return r;
}

// Writes the channel values of every frame; `previous` carries each joint's angles to the next
// frame so that the decomposition picks the nearest equivalent angles.
void write_frames(const Motion& m, const std::vector<int>& order, int precision, std::string& out) {
  const Skeleton& s = m.skeleton;
  std::vector<RotationAxes> axes(s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j) axes[j] = rotation_axes(s.channels[j]);
  std::vector<EulerAngles> previous(s.joint_count(), EulerAngles{0.0, 0.0, 0.0});
  for (int f = 0; f < m.frame_count; ++f) {
    bool first = true;
    for (int j : order) {
      const RotationAxes& ra = axes[j];
      if (ra.count > 0)
        previous[j] = euler_from_quat_near(m.rotation(f, j), ra.axes, ra.count, previous[j]);
      const Vec3 t = m.local_translation(f, j);
      for (size_t k = 0; k < s.channels[j].size(); ++k) {
        if (!first) out += ' ';
        first = false;
        const Channel c = s.channels[j][k];
        const int slot = ra.slot[k];
        const double value = !channel_is_rotation(c) ? t[static_cast<int>(channel_axis(c))]
                             : slot >= 0             ? rad_to_deg(previous[j][slot])
                                                     : 0.0;
        append_number(out, value, precision);
      }
    }
    out += '\n';
  }
}

}  // namespace

std::string bvh_text(const Motion& m, const BvhWriteOptions& options) {
  std::string out;
  size_t channels = 0;
  for (const auto& layout : m.skeleton.channels) channels += layout.size();
  out.reserve(4096 + channels * static_cast<size_t>(m.frame_count) * 12);
  const std::vector<int> order = HierarchyWriter(m.skeleton, options.precision, out).run();
  out += "MOTION\nFrames: " + std::to_string(m.frame_count) + "\nFrame Time: ";
  append_number(out, m.frame_time, 17);
  out += '\n';
  write_frames(m, order, options.precision, out);
  return out;
}

Status save_bvh(const Motion& motion, const std::string& path, const BvhWriteOptions& options) {
  if (std::string problem = problem_of(validate_motion(motion)); !problem.empty())
    return Error{path, 0, "cannot save an invalid motion: " + problem};
  return write_file_atomic(path, bvh_text(motion, options));
}

}  // namespace kosei
