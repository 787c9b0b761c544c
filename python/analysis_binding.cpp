// kosei.analyse() and kosei.Analysis: the core analysis (the one kosei-cli analyse runs), its
// curves and boundaries as numpy arrays, and its JSON exactly as the CLI writes it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/session/analysis_json.h"
#include "core/synthesis/synthesis.h"
#include "python/bindings.h"

namespace kosei::python {
namespace {

namespace py = pybind11;

using SharedAnalysis = std::shared_ptr<Analysis>;

// limb_effectors(name), or kosei.Error naming the option.
std::vector<BodyPart> effectors_from(const std::string& name, const char* option) {
  auto parts = limb_effectors(name);
  if (!parts)
    throw_error(std::string(option) +
                " must be left_hand, right_hand, left_foot, right_foot or all, got '" + name + "'");
  return std::move(*parts);
}

struct AnalyseArgs {
  std::vector<int> mirror;
  int reference = 0;
  std::string effector = "left_hand";
  std::string align_on = "all";
  std::optional<double> alpha, beta, smoothing;
  std::optional<int> band;
  int segments = 0;
  bool per_part = false;
  int threads = 0;
};

AnalysisOptions options_from(const AnalyseArgs& a, int count) {
  AnalysisOptions o;
  for (int k : a.mirror) {
    if (k < 0 || k >= count)
      throw_error("mirror needs performer indices from 0 to " + std::to_string(count - 1) +
                  ", got " + std::to_string(k));
    o.mirrored.push_back(k);
  }
  o.reference = a.reference;
  o.effectors = effectors_from(a.effector, "effector");
  o.alignment_effectors = effectors_from(a.align_on, "align_on");
  o.per_part = a.per_part;
  if (a.alpha) o.dtw.alpha = *a.alpha;
  if (a.beta) o.dtw.beta = *a.beta;
  if (a.band) o.dtw.band = *a.band;
  if (a.smoothing) o.velocity.smoothing_s = *a.smoothing;
  if (a.segments < 0) throw_error("segments must be 0 (automatic) or >= 1");
  o.mixture.components = a.segments;
  o.threads = a.threads;
  return o;
}

SharedAnalysis run_analysis(const std::vector<const Motion*>& motions,
                            std::optional<std::vector<std::string>> names, const AnalyseArgs& a) {
  const int count = static_cast<int>(motions.size());
  if (names && static_cast<int>(names->size()) != count)
    throw_error("analyse: " + std::to_string(names->size()) + " names for " +
                std::to_string(count) + " motions");
  const AnalysisOptions o = options_from(a, count);
  std::vector<NamedMotion> inputs;
  for (int k = 0; k < count; ++k)
    inputs.push_back({names ? (*names)[k] : "performer " + std::to_string(k), *motions[k]});
  Result<Analysis> r = [&] {
    py::gil_scoped_release unlocked;  // other Python threads (Dask workers) run meanwhile
    return analyse(std::move(inputs), o);
  }();
  return std::make_shared<Analysis>(value(std::move(r)));
}

// A read-only 1-D view of `v`, kept alive by `owner` (the Python Analysis).
template <typename T>
py::array view_of(const py::object& owner, const std::vector<T>& v) {
  return read_only(py::array(py::dtype::of<T>(), {static_cast<py::ssize_t>(v.size())}, {sizeof(T)},
                             v.empty() ? nullptr : v.data(), owner));
}

// Performer k's DTW path against the reference as a read-only (steps, 2) int32 view: column 0
// the reference's frame, column 1 performer k's.
py::array path_view(const py::object& owner, const DtwResult& d) {
  static_assert(sizeof(DtwStep) == 2 * sizeof(int), "DtwStep must be two packed ints");
  const py::ssize_t n = static_cast<py::ssize_t>(d.path.size());
  return read_only(py::array(py::dtype::of<int>(), {n, py::ssize_t{2}},
                             {py::ssize_t{sizeof(DtwStep)}, py::ssize_t{sizeof(int)}},
                             d.path.empty() ? nullptr : &d.path.front().i, owner));
}

py::dict gaussians_of(const GaussianMixture& m) {
  const size_t n = m.components.size();
  py::array_t<double> centre(n), sigma(n), weight(n), amplitude(n);
  for (size_t i = 0; i < n; ++i) {
    const GaussianComponent& c = m.components[i];
    centre.mutable_at(i) = c.centre;
    sigma.mutable_at(i) = c.sigma;
    weight.mutable_at(i) = c.weight;
    amplitude.mutable_at(i) = c.amplitude;
  }
  py::dict d;
  d["centre"] = centre;
  d["sigma"] = sigma;
  d["weight"] = weight;
  d["amplitude"] = amplitude;
  return d;
}

const Analysis& of(const py::object& self) {
  return *self.cast<const SharedAnalysis&>();
}

void bind_analysis_class(py::module_& m) {
  py::class_<Analysis, SharedAnalysis>(m, "Analysis",
                                       "The result of kosei.analyse(); arrays are read-only views.")
      .def_property_readonly("reference", [](const Analysis& a) { return a.reference; })
      .def_property_readonly("fps", [](const Analysis& a) { return a.fps; })
      .def_property_readonly("names",
                             [](const Analysis& a) {
                               std::vector<std::string> out;
                               for (const PerformerAnalysis& p : a.performers)
                                 out.push_back(p.name);
                               return out;
                             })
      .def_property_readonly(
          "performer_speeds",
          [](const py::object& s) {
            py::list out;
            for (const std::vector<double>& v : of(s).body.performer_speed)
              out.append(view_of(s, v));
            return out;
          },
          "Per performer, the normalised speed of the effectors whose sum is speed_curve, over "
          "its own frames at the analysis rate fps (the paper's figure 7, before alignment).")
      .def_property_readonly(
          "timeline",
          [](const py::object& s) {
            const Timeline& t = of(s).timeline;
            const py::ssize_t k = t.performers;
            return read_only(py::array(py::dtype::of<int>(), {py::ssize_t{t.length()}, k},
                                       {k * py::ssize_t{sizeof(int)}, py::ssize_t{sizeof(int)}},
                                       t.frames.empty() ? nullptr : t.frames.data(), s));
          },
          "The common timeline as a read-only (steps, performers) int32 view: row t holds every "
          "performer's frame at step t (the DTW paths merged; speed_curve, gaussians and "
          "boundaries are in its steps).")
      .def_property_readonly(
          "speed_curve", [](const py::object& s) { return view_of(s, of(s).body.speed_curve); },
          "The summed normalised speed per timeline step.")
      .def_property_readonly("gaussians",
                             [](const Analysis& a) { return gaussians_of(a.body.mixture); })
      .def_property_readonly(
          "background_level", [](const Analysis& a) { return a.body.mixture.background_level; },
          "The mixture's constant floor b (speed_curve units): the fitted curve is b plus the sum "
          "of amplitude * exp(-(t - centre)^2 / (2 sigma^2)) over the gaussians.")
      .def_property_readonly(
          "boundaries",
          [](const py::object& s) { return view_of(s, of(s).body.boundaries.position); },
          "Segment boundaries in timeline steps (the ends included).")
      .def_property_readonly(
          "confidence", [](const py::object& s) { return view_of(s, of(s).body.confidence); },
          "Each boundary's confidence in [0, 1].")
      .def_property_readonly("segment_count",
                             [](const Analysis& a) { return a.body.boundaries.segment_count(); })
      .def_property_readonly(
          "stop_frames",
          [](const py::object& s) {
            py::list out;
            for (const std::vector<int>& f : of(s).body.performer_frames) out.append(view_of(s, f));
            return out;
          },
          "Every performer's stop frames (its frames, strictly increasing).")
      .def_property_readonly("stop_confidence",
                             [](const Analysis& a) {
                               std::vector<std::vector<double>> out;
                               for (size_t k = 0; k < a.performers.size(); ++k)
                                 out.push_back(a.body.stop_confidences(static_cast<int>(k)));
                               return out;
                             })
      .def_property_readonly(
          "paths",
          [](const py::object& s) {
            py::list out;
            for (const DtwResult& d : of(s).alignments) out.append(path_view(s, d));
            return out;
          },
          "Per performer, its DTW path against the reference (empty for it).")
      .def_property_readonly("dtw_costs",
                             [](const Analysis& a) {
                               std::vector<double> out;
                               for (const DtwResult& d : a.alignments) out.push_back(d.cost);
                               return out;
                             })
      .def_property_readonly(
          "ratio_shape",
          [](const Analysis& a) {
            const RatioShape shape = value(ratio_shape(a));
            py::dict d;
            d["performers"] = shape.performers;
            d["body_segments"] = shape.body_segments;
            d["limb_segments"] = shape.limb_segments;
            return d;
          },
          "The entries kosei.Ratios.set() may override: performers, body_segments (stop times "
          "and poses at boundaries 0 .. body_segments, styles of segments 0 .. body_segments - "
          "1) and, per-part, limb_segments per kosei limb (left_hand, right_hand, left_foot, "
          "right_foot).")
      .def_property_readonly("warnings", [](const Analysis& a) { return a.warnings; })
      .def_property_readonly(
          "timings",
          [](const Analysis& a) {
            py::dict d;
            for (const StageTiming& t : a.timings) d[t.stage.c_str()] = t.ms;
            return d;
          },
          "Milliseconds per stage, and 'total'.")
      .def(
          "to_json",
          [](const Analysis& a, bool timings) {
            AnalysisJsonOptions o;
            o.timings = timings;
            return analysis_json(a, o).dump(1);
          },
          py::arg("timings") = false, "The analysis JSON that kosei-cli analyse writes.");
}

}  // namespace

void bind_analysis(py::module_& m) {
  bind_analysis_class(m);
  m.def(
      "analyse",
      [](const std::vector<const Motion*>& motions, std::optional<std::vector<std::string>> names,
         std::vector<int> mirror, int reference, std::string effector, std::string align_on,
         std::optional<double> alpha, std::optional<double> beta, std::optional<int> band,
         int segments, std::optional<double> smoothing, bool per_part, int threads) {
        AnalyseArgs a{std::move(mirror),
                      reference,
                      std::move(effector),
                      std::move(align_on),
                      alpha,
                      beta,
                      smoothing,
                      band,
                      segments,
                      per_part,
                      threads};
        return run_analysis(motions, std::move(names), a);
      },
      py::arg("motions"), py::arg("names") = py::none(), py::arg("mirror") = std::vector<int>{},
      py::arg("reference") = 0, py::arg("effector") = "left_hand", py::arg("align_on") = "all",
      py::arg("alpha") = py::none(), py::arg("beta") = py::none(), py::arg("band") = py::none(),
      py::arg("segments") = 0, py::arg("smoothing") = py::none(), py::arg("per_part") = false,
      py::arg("threads") = 0,
      "Analyses two or more performances of one dance, with kosei-cli analyse's options "
      "(mirror = --mirror, effector = --effector, align_on = --align-on, segments = --segments, "
      "0 automatic, ...). Errors raise kosei.Error.");
  // kosei spells British (analyse, synthesise, colour); the American spelling of the two entry
  // points a script calls first stays an alias, as kosei-cli's "analyze" command does.
  m.attr("analyze") = m.attr("analyse");
}

}  // namespace kosei::python
