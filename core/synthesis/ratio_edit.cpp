#include "core/synthesis/ratio_edit.h"

#include <cmath>

#include "core/analysis/analysis.h"
#include "core/model/body_map.h"

namespace kosei {

const char* aspect_label(Aspect aspect) {
  switch (aspect) {
    case Aspect::StopTime:
      return "stop time";
    case Aspect::StopPose:
      return "stop pose";
    case Aspect::Style:
      return "style";
  }
  return "";
}

const char* aspect_key(Aspect aspect) {
  switch (aspect) {
    case Aspect::StopTime:
      return "stop_time";
    case Aspect::StopPose:
      return "stop_pose";
    case Aspect::Style:
      return "style";
  }
  return "";
}

bool parse_aspect(const std::string& key, Aspect& aspect) {
  for (Aspect a : kAspects) {
    if (key == aspect_key(a)) {
      aspect = a;
      return true;
    }
  }
  return false;
}

BlendRatios even_ratios(const RatioShape& shape) {
  return uniform_ratios(shape, 0.5, 0.5, 0.5);
}

int list_count(const BlendRatios& ratios) {
  return 1 + static_cast<int>(ratios.limbs.size());
}

std::string list_label(int list) {
  if (list == 0) return "body";
  std::string name = body_part_name(kLimbParts[static_cast<size_t>(list - 1)]);
  for (char& c : name)
    if (c == '_') c = ' ';
  return name;
}

const ListRatios& list_ratios(const BlendRatios& ratios, int list) {
  return list == 0 ? ratios.body : ratios.limbs[static_cast<size_t>(list - 1)];
}

ListRatios& list_ratios(BlendRatios& ratios, int list) {
  return list == 0 ? ratios.body : ratios.limbs[static_cast<size_t>(list - 1)];
}

const std::vector<double>& aspect_values(const ListRatios& l, Aspect aspect) {
  switch (aspect) {
    case Aspect::StopTime:
      return l.stop_time;
    case Aspect::StopPose:
      return l.stop_pose;
    case Aspect::Style:
      break;
  }
  return l.style;
}

std::vector<double>& aspect_values(ListRatios& l, Aspect aspect) {
  return const_cast<std::vector<double>&>(aspect_values(static_cast<const ListRatios&>(l), aspect));
}

namespace {

void set_entry(std::vector<double>& v, int entry, std::span<const double> w) {
  for (size_t k = 0; k < w.size(); ++k) v[static_cast<size_t>(entry) * w.size() + k] = w[k];
}

}  // namespace

int entry_count(const BlendRatios& ratios, int list, Aspect aspect) {
  if (ratios.performers <= 0) return 0;
  return static_cast<int>(aspect_values(list_ratios(ratios, list), aspect).size()) /
         ratios.performers;
}

double ratio_value(const BlendRatios& ratios, int list, Aspect aspect, int entry) {
  return aspect_values(list_ratios(ratios, list),
                       aspect)[static_cast<size_t>(entry * ratios.performers)];
}

void set_ratio_value(BlendRatios& ratios, int list, Aspect aspect, int entry, double r) {
  set_entry(aspect_values(list_ratios(ratios, list), aspect), entry,
            performer_weights(ratios.performers, r));
}

void set_aspect_value(BlendRatios& ratios, Aspect aspect, double r) {
  const std::vector<double> w = performer_weights(ratios.performers, r);
  for (int list = 0; list < list_count(ratios); ++list) {
    std::vector<double>& v = aspect_values(list_ratios(ratios, list), aspect);
    for (int e = 0; e < entry_count(ratios, list, aspect); ++e) set_entry(v, e, w);
  }
}

double aspect_value(const BlendRatios& ratios, Aspect aspect) {
  const std::vector<double>& first = aspect_values(ratios.body, aspect);
  if (first.empty()) return NAN;
  const std::span<const double> w(first.data(), static_cast<size_t>(ratios.performers));
  for (int list = 0; list < list_count(ratios); ++list) {
    const std::vector<double>& v = aspect_values(list_ratios(ratios, list), aspect);
    for (size_t i = 0; i < v.size(); ++i)
      if (v[i] != w[i % w.size()]) return NAN;
  }
  return w[0];
}

bool entry_has_effect(const BlendRatios& ratios, int list, Aspect aspect, int entry) {
  if (aspect != Aspect::StopTime) return true;
  if (entry == 0) return false;
  return list == 0 || entry + 1 < entry_count(ratios, list, aspect);
}

}  // namespace kosei
