#include "core/synthesis/blend_ratios.h"

#include <cmath>
#include <cstdio>

#include "core/analysis/analysis.h"

namespace kosei {

namespace {

// A short decimal for messages ("1.2", "-0.5").
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// `weights` repeated `entries` times.
std::vector<double> repeated(std::span<const double> weights, int entries) {
  std::vector<double> out;
  out.reserve(weights.size() * static_cast<size_t>(entries));
  for (int e = 0; e < entries; ++e) out.insert(out.end(), weights.begin(), weights.end());
  return out;
}

ListRatios uniform_list(int segments, std::span<const double> stop_time,
                        std::span<const double> stop_pose, std::span<const double> style) {
  return {repeated(stop_time, segments + 1), repeated(stop_pose, segments + 1),
          repeated(style, segments)};
}

std::vector<double> one_hot(int performers, int k) {
  std::vector<double> w(performers, 0.0);
  w[k] = 1.0;
  return w;
}

std::string list_name(int limb) {
  return limb < 0 ? "body" : body_part_name(kLimbParts[limb]);
}

// The first problem of one aspect with `entries` weight vectors of K entries, or "".
std::string check_aspect(const std::vector<double>& aspect, int entries, int performers,
                         const std::string& what) {
  if (aspect.size() != static_cast<size_t>(entries) * performers)
    return what + ": " + std::to_string(aspect.size()) + " weights, expected " +
           std::to_string(entries) + " entries of " + std::to_string(performers);
  for (int e = 0; e < entries; ++e) {
    double sum = 0.0;
    for (double w : entry_weights(aspect, e, performers)) {
      if (!std::isfinite(w) || w < kMinBlendWeight || w > kMaxBlendWeight)
        return what + " " + std::to_string(e) + ": weight " + number(w) + " is not a number in [" +
               number(kMinBlendWeight) + ", " + number(kMaxBlendWeight) + "]";
      sum += w;
    }
    if (std::abs(sum - 1.0) > 1e-9)
      return what + " " + std::to_string(e) + ": weights sum to " + number(sum) + ", not 1";
  }
  return {};
}

std::string check_list(const ListRatios& l, int segments, int performers, int limb) {
  const std::string name = list_name(limb);
  if (std::string p = check_aspect(l.stop_time, segments + 1, performers, name + " stop_time");
      !p.empty())
    return p;
  if (std::string p = check_aspect(l.stop_pose, segments + 1, performers, name + " stop_pose");
      !p.empty())
    return p;
  return check_aspect(l.style, segments, performers, name + " style");
}

}  // namespace

std::vector<double> performer_weights(int performers, double r) {
  std::vector<double> w(performers, (1.0 - r) / (performers - 1));
  w[0] = r;
  return w;
}

BlendRatios uniform_ratios(const RatioShape& shape, std::span<const double> stop_time,
                           std::span<const double> stop_pose, std::span<const double> style) {
  BlendRatios r;
  r.performers = shape.performers;
  r.body = uniform_list(shape.body_segments, stop_time, stop_pose, style);
  for (int segments : shape.limb_segments)
    r.limbs.push_back(uniform_list(segments, stop_time, stop_pose, style));
  return r;
}

BlendRatios uniform_ratios(const RatioShape& shape, double stop_time, double stop_pose,
                           double style) {
  const int k = shape.performers;
  return uniform_ratios(shape, performer_weights(k, stop_time), performer_weights(k, stop_pose),
                        performer_weights(k, style));
}

BlendRatios equal_ratios(const RatioShape& shape) {
  const double w = 1.0 / shape.performers;
  return uniform_ratios(shape, w, w, w);
}

BlendRatios performer_ratios(const RatioShape& shape, int k) {
  const std::vector<double> w = one_hot(shape.performers, k);
  return uniform_ratios(shape, w, w, w);
}

BlendRatios style_transfer(const RatioShape& shape, int style_from, int timing_from) {
  const std::vector<double> timing = one_hot(shape.performers, timing_from);
  return uniform_ratios(shape, timing, timing, one_hot(shape.performers, style_from));
}

void set_every_entry(BlendRatios& ratios, std::vector<double> ListRatios::*aspect,
                     std::span<const double> weights) {
  const int k = ratios.performers;
  auto set = [&](ListRatios& l) {
    std::vector<double>& a = l.*aspect;
    a = repeated(weights, static_cast<int>(a.size()) / k);
  };
  set(ratios.body);
  for (ListRatios& l : ratios.limbs) set(l);
}

RatioShape ratio_shape_of(const BlendRatios& ratios) {
  RatioShape s;
  s.performers = ratios.performers;
  if (ratios.performers <= 0) return s;
  s.body_segments = static_cast<int>(ratios.body.style.size()) / ratios.performers;
  for (const ListRatios& l : ratios.limbs)
    s.limb_segments.push_back(static_cast<int>(l.style.size()) / ratios.performers);
  return s;
}

namespace {

// The first problem validate_ratios() reports, empty when there is none.
std::string ratios_problem(const BlendRatios& r, const RatioShape& shape) {
  if (r.performers != shape.performers)
    return "the ratios are for " + std::to_string(r.performers) + " performers, the analysis has " +
           std::to_string(shape.performers);
  if (r.limbs.size() != shape.limb_segments.size())
    return "the ratios have " + std::to_string(r.limbs.size()) + " limb lists, the analysis has " +
           std::to_string(shape.limb_segments.size()) +
           (shape.limb_segments.empty() ? " (it is not in per-part mode)" : "");
  if (std::string p = check_list(r.body, shape.body_segments, r.performers, -1); !p.empty())
    return p;
  for (size_t l = 0; l < r.limbs.size(); ++l)
    if (std::string p =
            check_list(r.limbs[l], shape.limb_segments[l], r.performers, static_cast<int>(l));
        !p.empty())
      return p;
  if (!std::isfinite(r.style_gain) || r.style_gain < kMinStyleGain || r.style_gain > kMaxStyleGain)
    return "style gain " + number(r.style_gain) + " is not a number in [" + number(kMinStyleGain) +
           ", " + number(kMaxStyleGain) + "]";
  return {};
}

}  // namespace

Status validate_ratios(const BlendRatios& r, const RatioShape& shape) {
  return status_from_problem(ratios_problem(r, shape));
}

}  // namespace kosei
