// kosei.Ratios, kosei.blend(), kosei.synthesise() (alias synthesize): the blend kosei-cli blend
// writes, from an Analysis and the CLI's ratio options plus per-entry overrides, through the
// same core calls (apply_ratio_settings(), validate_ratios(), blend_output(),
// blend_contacts_json()).
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/contacts/blend_output.h"
#include "core/session/blend_json.h"
#include "core/synthesis/ratio_settings.h"
#include "core/synthesis/synthesis.h"
#include "python/bindings.h"

namespace kosei::python {
namespace {

namespace py = pybind11;

// The ratio options of kosei-cli blend, plus overrides of single entries.
struct Ratios {
  RatioSettings settings;
  bool contact_cleanup = true;  // as kosei-cli blend without --no-contact-cleanup
};

// A ratio as Python gives it: a number (performer 0's weight) or one weight per performer.
GivenWeights given_from(const py::handle& v, const std::string& what) {
  if (py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v))
    throw_error(what + " must be a number or a sequence of weights, got a string");
  if (py::isinstance<py::sequence>(v) || py::isinstance<py::array>(v)) {
    try {
      return v.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
      throw_error(what + " must be a sequence of numbers");
    }
  }
  try {
    return {v.cast<double>()};
  } catch (const py::cast_error&) {
    throw_error(what + " must be a number or a sequence of weights, got " +
                std::string(py::str(py::type::handle_of(v).attr("__name__"))));
  }
}

py::object given_to_python(const std::optional<GivenWeights>& g) {
  if (!g) return py::none();
  if (g->size() == 1) return py::float_((*g)[0]);
  return py::cast(*g);
}

Aspect aspect_from(const std::string& key) {
  Aspect a{};
  if (!parse_aspect(key, a))
    throw_error("aspect must be stop_time, stop_pose or style, got '" + key + "'");
  return a;
}

// "body" = 0, a limb = 1 + its kLimbParts index (ratio_edit.h's list numbering).
int list_from(const std::string& part) {
  if (part == "body") return 0;
  BodyPart p{};
  if (parse_body_part(part, p))
    for (size_t i = 0; i < kLimbParts.size(); ++i)
      if (kLimbParts[i] == p) return static_cast<int>(i) + 1;
  throw_error("part must be body, left_hand, right_hand, left_foot or right_foot, got '" + part +
              "'");
}

std::string part_name(int list) {
  return list == 0 ? "body" : body_part_name(kLimbParts[static_cast<size_t>(list - 1)]);
}

void set_master(Ratios& r, Aspect a, const py::object& v) {
  auto& slot = r.settings.master[static_cast<int>(a)];
  if (v.is_none())
    slot.reset();
  else
    slot = given_from(v, aspect_key(a));
}

Ratios make_ratios(const py::object& stop_time, const py::object& stop_pose,
                   const py::object& style, std::optional<double> style_gain,
                   bool contact_cleanup) {
  Ratios r;
  set_master(r, Aspect::StopTime, stop_time);
  set_master(r, Aspect::StopPose, stop_pose);
  set_master(r, Aspect::Style, style);
  r.settings.style_gain = style_gain;
  r.contact_cleanup = contact_cleanup;
  return r;
}

// The full ratios of `analysis` for `r`, checked: kosei.Error names the bad setting.
BlendRatios blend_ratios_for(const Analysis& analysis, const Ratios& r) {
  const RatioShape shape = value(ratio_shape(analysis));
  BlendRatios out = value(apply_ratio_settings(equal_ratios(shape), r.settings));
  if (std::string p = problem_of(validate_ratios(out, shape)); !p.empty()) throw_error(p);
  return out;
}

// The result of kosei.blend().
struct Blend {
  Motion motion;
  std::string contacts_json;  // blend_contacts_json(), as kosei-cli blend prints it
  double synthesis_ms = 0.0;
};

std::shared_ptr<Blend> run_blend(const std::shared_ptr<Analysis>& analysis,
                                 const std::optional<Ratios>& ratios) {
  const Ratios r = ratios.value_or(Ratios{});
  const BlendRatios full = blend_ratios_for(*analysis, r);
  Result<BlendOutput> out = [&] {
    py::gil_scoped_release unlocked;
    return blend_output(*analysis, full, r.contact_cleanup);
  }();
  BlendOutput done = value(std::move(out));
  auto blend = std::make_shared<Blend>();
  blend->contacts_json = blend_contacts_json(*analysis, done).dump();
  blend->synthesis_ms = done.synthesis_ms;
  blend->motion = std::move(done.motion);
  return blend;
}

void bind_ratios(py::module_& m) {
  py::class_<Ratios>(
      m, "Ratios",
      "Blend ratios as kosei-cli blend takes them: stop_time, stop_pose, style "
      "(performer 0's weight r, the others sharing 1 - r; or one weight per "
      "performer; None: the equal blend), style_gain, contact_cleanup, and per-entry "
      "overrides with set().")
      .def(py::init(&make_ratios), py::arg("stop_time") = py::none(),
           py::arg("stop_pose") = py::none(), py::arg("style") = py::none(),
           py::arg("style_gain") = py::none(), py::arg("contact_cleanup") = true)
      .def_property(
          "stop_time", [](const Ratios& r) { return given_to_python(r.settings.master[0]); },
          [](Ratios& r, const py::object& v) { set_master(r, Aspect::StopTime, v); })
      .def_property(
          "stop_pose", [](const Ratios& r) { return given_to_python(r.settings.master[1]); },
          [](Ratios& r, const py::object& v) { set_master(r, Aspect::StopPose, v); })
      .def_property(
          "style", [](const Ratios& r) { return given_to_python(r.settings.master[2]); },
          [](Ratios& r, const py::object& v) { set_master(r, Aspect::Style, v); })
      .def_property(
          "style_gain", [](const Ratios& r) { return r.settings.style_gain; },
          [](Ratios& r, std::optional<double> g) { r.settings.style_gain = g; })
      .def_readwrite("contact_cleanup", &Ratios::contact_cleanup)
      .def(
          "set",
          [](Ratios& r, const std::string& aspect, int entry, const py::object& weights,
             const std::string& part) -> Ratios& {
            const Aspect a = aspect_from(aspect);
            r.settings.overrides.push_back(
                {list_from(part), a, entry, given_from(weights, aspect_key(a))});
            return r;
          },
          py::arg("aspect"), py::arg("entry"), py::arg("weights"), py::arg("part") = "body",
          py::return_value_policy::reference_internal,
          "Overrides one entry after the masters: aspect 'stop_time' or 'stop_pose' at boundary "
          "`entry` (0 .. segments), 'style' of segment `entry`, in the body's list or (per-part "
          "analyses) a limb's. Returns self. Out-of-range entries raise kosei.Error at blend time.")
      .def_property_readonly(
          "overrides",
          [](const Ratios& r) {
            py::list out;
            for (const RatioOverride& o : r.settings.overrides)
              out.append(py::make_tuple(aspect_key(o.aspect), o.entry, given_to_python(o.weights),
                                        part_name(o.list)));
            return out;
          },
          "The overrides as (aspect, entry, weights, part), in order.")
      .def("__repr__", [](const Ratios& r) {
        auto text = [](const std::optional<GivenWeights>& g) {
          return std::string(py::repr(given_to_python(g)));
        };
        return "<kosei.Ratios stop_time=" + text(r.settings.master[0]) +
               " stop_pose=" + text(r.settings.master[1]) + " style=" + text(r.settings.master[2]) +
               " overrides=" + std::to_string(r.settings.overrides.size()) + ">";
      });
}

}  // namespace

void bind_synthesis(py::module_& m) {
  bind_ratios(m);
  py::class_<Blend, std::shared_ptr<Blend>>(m, "Blend", "The result of kosei.blend().")
      .def_property_readonly(
          "motion", [](const Blend& b) -> const Motion& { return b.motion; },
          py::return_value_policy::reference_internal,
          "The blend (its feet cleaned unless contact_cleanup is off).")
      .def_property_readonly(
          "contacts",
          [](const Blend& b) { return py::module_::import("json").attr("loads")(b.contacts_json); },
          "The contact report kosei-cli blend prints as \"contacts\": cleanup, "
          "cleanup_strength, inputs, raw_blend, cleaned_blend (sliding_cm_per_s, ..., "
          "penetration_share), left_contacts, right_contacts, cleanup_ms.")
      .def_readonly("synthesis_ms", &Blend::synthesis_ms);
  const char* doc =
      "The blend of an Analysis with Ratios (default: the equal blend), as kosei-cli blend "
      "writes it. Bad ratios raise kosei.Error.";
  m.def("blend", &run_blend, py::arg("analysis"), py::arg("ratios") = py::none(), doc);
  auto synthesise = [](const std::shared_ptr<Analysis>& a, const std::optional<Ratios>& r) {
    return std::move(run_blend(a, r)->motion);
  };
  m.def("synthesise", synthesise, py::arg("analysis"), py::arg("ratios") = py::none(),
        "kosei.blend(analysis, ratios).motion.");
  m.def("synthesize", synthesise, py::arg("analysis"), py::arg("ratios") = py::none(),
        "Alias of kosei.synthesise().");
}

}  // namespace kosei::python
