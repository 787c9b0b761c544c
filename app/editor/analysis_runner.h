// Runs core's analyse() on a worker thread so the UI never waits for it. The app submits a job
// whenever the inputs (performers, mirroring, AnalysisSettings) change; a job submitted while
// another runs waits and replaces any older waiting job, and a finished job whose inputs are no
// longer the latest is dropped. The finished Analysis (or its error) is handed to the UI thread
// under a mutex by poll().
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/editor/app_state.h"
#include "core/analysis/analysis.h"

namespace kosei {

// The inputs of one analysis run: the performers' original motions with their mirroring, and the
// user's settings. Equal inputs give the same analysis.
struct AnalysisRequest {
  std::vector<NamedMotion> performers;
  AnalysisOptions options;
};

// The request for the current state: every performer's original motion, the performers marked
// `mirrored` as AnalysisOptions::mirrored, and `settings` as effector, DTW alpha/beta, mixture
// components and velocity smoothing (the reference clamped to the performers).
AnalysisRequest make_analysis_request(const AppState& state);

// The fingerprint that decides whether the state needs a new analysis: settings, performer
// count, each performer's mirroring and frame count.
struct AnalysisKey {
  AnalysisSettings settings;
  std::vector<int> mirrored;
  std::vector<int> frames;
  bool operator==(const AnalysisKey&) const = default;
};
AnalysisKey analysis_key(const AppState& state);

// Makes state.blend adopt state.analysis.result (with state.blend_view.pending, then cleared);
// a failure goes to state.blend_view.error. Called when an analysis is published.
void adopt_blend(AppState& state);

class AnalysisRunner {
 public:
  AnalysisRunner() = default;
  AnalysisRunner(const AnalysisRunner&) = delete;
  AnalysisRunner& operator=(const AnalysisRunner&) = delete;
  // Waits for a running job (analyse() cannot be interrupted).
  ~AnalysisRunner();

  // Starts an analysis of `state` when analysis_key(state) differs from the last submitted one
  // (with at least two performers, and not while state.analysis.editing), then publishes a finished
  // job into state.analysis (result or error, warnings, timing) and keeps
  // state.analysis.status.running/elapsed_s current. Never blocks on the worker. Call once per UI
  // frame.
  void update(AppState& state);

  // Blocks until no job runs or waits, then publishes like update(). For headless screenshots.
  void wait(AppState& state);

 private:
  struct Job {
    std::optional<Result<Analysis>> result;  // set by the worker under mutex_
    std::chrono::steady_clock::time_point started;
    double seconds = 0.0;  // wall time of analyse(), set by the worker
  };
  void start(AnalysisRequest request);
  void publish_finished(AppState& state);

  std::mutex mutex_;
  std::atomic<bool> done_{false};
  std::atomic<double> progress_{0.0};       // of the running job, set by its progress callback
  std::unique_ptr<Job> job_;                // the running or finished job, null when idle
  std::optional<AnalysisRequest> pending_;  // submitted while job_ ran
  std::optional<AnalysisKey> submitted_;    // key of the latest submitted request
  std::jthread worker_;
};

}  // namespace kosei
