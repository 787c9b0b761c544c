// kosei.Motion: a core Motion whose large arrays Python reads as numpy views (no copies), and
// its construction from arrays coming from anywhere (AIST++, SMPL fits, other tools).
#include "python/bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "core/formats/motion_io.h"
#include "core/model/smpl_motion.h"
#include "core/model/smpl_skeleton.h"
#include "core/prepare/mirror.h"

namespace kosei::python {
namespace {

namespace py = pybind11;

static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles (x, y, z, w)");
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

// A read-only numpy view of `count` rows of `width` doubles each `stride` bytes apart, shaped
// `shape`, kept alive by `owner` (the Python Motion).
py::array view(const py::object& owner, const double* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  return read_only(
      py::array(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner));
}

py::array rotations_view(const py::object& self) {
  const Motion& m = self.cast<const Motion&>();
  const py::ssize_t j = m.joint_count(), q = sizeof(Quat), d = sizeof(double);
  return view(self, m.rotations.empty() ? nullptr : m.rotations.front().coeffs().data(),
              {m.frame_count, j, 4}, {j * q, q, d});
}

py::array vec3_view(const py::object& self, const std::vector<Vec3>& v, py::ssize_t rows,
                    py::ssize_t columns) {
  const py::ssize_t s = sizeof(Vec3), d = sizeof(double);
  const double* data = v.empty() ? nullptr : v.front().data();
  if (columns == 0) return view(self, data, {rows, 3}, {s, d});
  return view(self, data, {rows, columns, 3}, {columns * s, s, d});
}

std::vector<Vec3> vec3_rows(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                            py::ssize_t rows, const char* what) {
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != 3)
    throw_error("Motion.from_arrays: " + std::string(what) + " must have shape (" +
                std::to_string(rows) + ", 3), got " + shape_text(a));
  std::vector<Vec3> out(static_cast<size_t>(rows));
  const double* p = a.data();
  for (py::ssize_t r = 0; r < rows; ++r) out[r] = Vec3(p[3 * r], p[3 * r + 1], p[3 * r + 2]);
  return out;
}

// Root: 6 channels (position, then Z X Y rotation, the common BVH layout); others: 3 rotations.
Skeleton skeleton_from(const std::vector<std::string>& names, const std::vector<int>& parents,
                       std::vector<Vec3> offsets) {
  if (names.size() != parents.size() || names.size() != offsets.size())
    throw_error("Motion.from_arrays: names, parents and offsets must have one entry per joint (" +
                std::to_string(names.size()) + ", " + std::to_string(parents.size()) + ", " +
                std::to_string(offsets.size()) + ")");
  Skeleton s;
  s.names = names;
  s.parents = parents;
  s.offsets = std::move(offsets);
  s.end_sites.assign(names.size(), std::nullopt);
  using C = Channel;
  for (size_t j = 0; j < names.size(); ++j)
    s.channels.push_back(j == 0 ? std::vector<C>{C::Xposition, C::Yposition, C::Zposition,
                                                 C::Zrotation, C::Xrotation, C::Yrotation}
                                : std::vector<C>{C::Zrotation, C::Xrotation, C::Yrotation});
  if (std::string e = problem_of(validate_skeleton(s)); !e.empty())
    throw_error("Motion.from_arrays: " + e);
  return s;
}

// rotations: frames x joints x 4 quaternions in (x, y, z, w) order, as Motion.rotations reads.
Motion motion_from_arrays(
    const std::vector<std::string>& names, const std::vector<int>& parents,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& offsets,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& rotations,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& root, double fps) {
  const py::ssize_t joints = static_cast<py::ssize_t>(names.size());
  if (!(fps > 0.0)) throw_error("Motion.from_arrays: fps must be > 0, got " + std::to_string(fps));
  if (rotations.ndim() != 3 || rotations.shape(1) != joints || rotations.shape(2) != 4)
    throw_error("Motion.from_arrays: rotations must have shape (frames, " + std::to_string(joints) +
                ", 4), got " + shape_text(rotations));
  Motion m;
  m.skeleton = skeleton_from(names, parents, vec3_rows(offsets, joints, "offsets"));
  m.frame_time = 1.0 / fps;
  m.frame_count = static_cast<int>(rotations.shape(0));
  m.root_positions = vec3_rows(root, m.frame_count, "root_translation");
  m.rotations.resize(static_cast<size_t>(m.frame_count) * joints);
  const double* q = rotations.data();
  for (size_t i = 0; i < m.rotations.size(); ++i)
    m.rotations[i] = Quat(q[4 * i + 3], q[4 * i], q[4 * i + 1], q[4 * i + 2]);
  if (std::string e = problem_of(validate_motion(m)); !e.empty())
    throw_error("Motion.from_arrays: " + e);
  return m;
}

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// kosei.smpl_motion(): the array shapes checked here, everything else by the core's
// smpl_motion() (frame counts, finite numbers, fps).
Motion smpl_from_arrays(const Doubles& poses, const Doubles& trans, double fps) {
  const bool flat = poses.ndim() == 2 && poses.shape(1) == 3 * kSmplJointCount;
  const bool triples =
      poses.ndim() == 3 && poses.shape(1) == kSmplJointCount && poses.shape(2) == 3;
  if (!flat && !triples)
    throw_error("smpl_motion: poses must have shape (frames, 72) or (frames, 24, 3), got " +
                shape_text(poses));
  if (trans.ndim() != 2 || trans.shape(1) != 3)
    throw_error("smpl_motion: trans must have shape (frames, 3), got " + shape_text(trans));
  if (trans.shape(0) != poses.shape(0))
    throw_error("smpl_motion: poses have " + std::to_string(poses.shape(0)) + " frames, trans " +
                std::to_string(trans.shape(0)));
  return value(smpl_motion({poses.data(), static_cast<size_t>(poses.size())},
                           {trans.data(), static_cast<size_t>(trans.size())}, fps));
}

}  // namespace

void bind_motion(py::module_& m) {
  py::class_<Motion>(m, "Motion",
                     "A performance: a skeleton and its animation, frames x joints, read-only "
                     "numpy views of the data (quaternions in (x, y, z, w) order).")
      .def_static("from_arrays", &motion_from_arrays, py::arg("names"), py::arg("parents"),
                  py::arg("offsets"), py::arg("rotations"), py::arg("root_translation"),
                  py::arg("fps"),
                  "A Motion from joint names, parent indices (-1 for the root, parents before "
                  "children), rest offsets (joints x 3), local rotations (frames x joints x 4, "
                  "unit quaternions x, y, z, w) and root translations (frames x 3) at fps.")
      .def_property_readonly("names", [](const Motion& s) { return s.skeleton.names; })
      .def_property_readonly("parents", [](const Motion& s) { return s.skeleton.parents; })
      .def_property_readonly("offsets",
                             [](const py::object& self) {
                               const Motion& s = self.cast<const Motion&>();
                               return vec3_view(self, s.skeleton.offsets, s.joint_count(), 0);
                             })
      .def_property_readonly("rotations", &rotations_view)
      .def_property_readonly("root_translation",
                             [](const py::object& self) {
                               const Motion& s = self.cast<const Motion&>();
                               return vec3_view(self, s.root_positions, s.frame_count, 0);
                             })
      .def_property_readonly("fps", &Motion::fps)
      .def_property_readonly("frame_count", [](const Motion& s) { return s.frame_count; })
      .def_property_readonly("joint_count", &Motion::joint_count)
      .def(
          "mirrored", [](const Motion& s) { return mirror_motion(s, find_body_map(s.skeleton)); },
          "Its left/right mirror image (as analyse(mirror=...) mirrors a performer): every "
          "joint takes its partner's reflected data, the root path is reflected across the "
          "sagittal plane. Mirroring twice gives back the motion to rounding.")
      .def(
          "save", [](const Motion& s, const std::string& path) { check(save_motion(s, path)); },
          py::arg("path"), "Writes the motion as .bvh, .gltf or .glb (atomically).")
      .def("__repr__", [](const Motion& s) {
        return "<kosei.Motion " + std::to_string(s.joint_count()) + " joints, " +
               std::to_string(s.frame_count) + " frames at " + std::to_string(s.fps()) + " fps>";
      });
  m.def("smpl_motion", &smpl_from_arrays, py::arg("poses"), py::arg("trans"), py::arg("fps"),
        "A Motion on the standard 24-joint SMPL skeleton (built in: the mean-shape offsets, "
        "metres, Y up) from axis-angle poses (frames x 72 or frames x 24 x 3, SMPL's joint "
        "order, local to the parent) and root translations (frames x 3, metres; AIST++: "
        "smpl_trans / smpl_scaling) at fps. Bad shapes or numbers raise kosei.Error.");
  m.def(
      "load", [](const std::string& path) { return value(load_motion(path)); }, py::arg("path"),
      "Loads a .bvh, .gltf or .glb file; a bad file raises kosei.Error('FILE:LINE: message').");
}

}  // namespace kosei::python
