#include "core/contacts/blend_output.h"

#include <chrono>

#include "core/contacts/blend_contacts.h"
#include "core/synthesis/synthesis.h"

namespace kosei {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

Result<BlendOutput> blend_output(const Analysis& analysis, const BlendRatios& ratios,
                                 bool cleanup) {
  const auto start = Clock::now();
  auto synthesiser = Synthesiser::create(analysis, ratios);
  const double synthesis_ms = ms_since(start);
  if (!synthesiser) return synthesiser.error();
  auto contacts = performer_contacts(analysis);
  if (!contacts) return contacts.error();
  const auto cleanup_start = Clock::now();
  auto cleaned = clean_blend(analysis, *synthesiser, *contacts);
  const double cleanup_ms = ms_since(cleanup_start);
  if (!cleaned) return cleaned.error();
  BlendOutput out;
  out.report = blend_contact_report(analysis, *synthesiser, *contacts, *cleaned);
  for (int foot = 0; foot < 2; ++foot)
    out.contact_counts[foot] = static_cast<int>(cleaned->contacts.feet[foot].intervals.size());
  out.cleanup = cleanup;
  out.cleanup_strength = cleanup ? blend_cleanup_strength(ratios) : 0.0;
  out.synthesis_ms = synthesis_ms;
  out.cleanup_ms = cleanup_ms;
  out.motion = cleanup ? std::move(cleaned->motion) : synthesiser->motion();
  return out;
}

}  // namespace kosei
