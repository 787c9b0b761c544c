#include "app/editor/analysis_runner.h"

#include <algorithm>

namespace kosei {

AnalysisRequest make_analysis_request(const AppState& state) {
  const AnalysisSettings& s = state.analysis.settings;
  AnalysisRequest request;
  const int count = static_cast<int>(state.performers.size());
  for (int k = 0; k < count; ++k) {
    const Performer& p = state.performers[static_cast<size_t>(k)];
    request.performers.push_back({p.name, p.original});
    if (p.mirrored) request.options.mirrored.push_back(k);
  }
  AnalysisOptions& o = request.options;
  o.reference = std::clamp(s.reference, 0, std::max(count - 1, 0));
  o.effectors = {static_cast<BodyPart>(s.effector)};
  o.dtw.alpha = s.alpha;
  o.dtw.beta = s.beta;
  o.mixture.components = s.gaussians;
  o.velocity.smoothing_s = s.smoothing_s;
  if (s.per_part) {
    o.per_part = true;
    o.effectors.assign(kLimbParts.begin(), kLimbParts.end());
  }
  return request;
}

AnalysisKey analysis_key(const AppState& state) {
  AnalysisKey key;
  key.settings = state.analysis.settings;
  for (const Performer& p : state.performers) {
    key.mirrored.push_back(p.mirrored ? 1 : 0);
    key.frames.push_back(p.original.frame_count);
  }
  return key;
}

AnalysisRunner::~AnalysisRunner() {
  if (worker_.joinable()) worker_.join();
}

void AnalysisRunner::start(AnalysisRequest request) {
  job_ = std::make_unique<Job>();
  job_->started = std::chrono::steady_clock::now();
  done_ = false;
  progress_ = 0.0;
  request.options.progress = [this](double done) { progress_ = done; };
  worker_ = std::jthread([this, job = job_.get(), request = std::move(request)]() mutable {
    const auto begin = std::chrono::steady_clock::now();
    Result<Analysis> result = analyse(std::move(request.performers), request.options);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - begin;
    const std::lock_guard lock(mutex_);
    job->result.emplace(std::move(result));
    job->seconds = took.count();
    done_ = true;
  });
}

void AnalysisRunner::publish_finished(AppState& state) {
  if (!job_ || !done_) return;
  if (worker_.joinable()) worker_.join();
  std::unique_ptr<Job> finished;
  {
    const std::lock_guard lock(mutex_);
    finished = std::move(job_);
  }
  done_ = false;
  if (pending_) {  // the finished job analysed outdated inputs: drop it, run the latest
    start(std::move(*pending_));
    pending_.reset();
    return;
  }
  AnalysisView& view = state.analysis;
  view.status.elapsed_s = finished->seconds;
  view.hovered_segment = -1;
  Result<Analysis>& result = *finished->result;
  if (!result) {
    view.status.error = result.error().what();
    view.status.warnings.clear();
    view.result.reset();
    state.blend.clear();
    return;
  }
  view.status.error.clear();
  view.status.warnings = result->warnings;
  view.result = std::make_shared<const Analysis>(std::move(result).value());
  adopt_blend(state);
}

void adopt_blend(AppState& state) {
  BlendEditView& edit = state.blend_view;
  const Status s = state.blend.adopt(state.analysis.result, edit.pending);
  edit.pending.reset();
  edit.error = s ? "" : "blend: " + s.error().what();
  if (state.blend.ready())
    edit.list = std::clamp(edit.list, 0, list_count(state.blend.ratios()) - 1);
  state.requests.relayout = true;
}

void AnalysisRunner::update(AppState& state) {
  const AnalysisKey key = analysis_key(state);
  if (state.performers.size() >= 2 && !state.analysis.editing &&
      (!submitted_ || *submitted_ != key)) {
    submitted_ = key;
    AnalysisRequest request = make_analysis_request(state);
    if (job_)
      pending_ = std::move(request);
    else
      start(std::move(request));
  }
  publish_finished(state);
  AnalysisStatus& status = state.analysis.status;
  status.running = job_ != nullptr;
  status.progress = job_ ? progress_.load() : 1.0;
  if (job_) {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - job_->started;
    status.elapsed_s = elapsed.count();
  }
}

void AnalysisRunner::wait(AppState& state) {
  update(state);
  while (job_) {
    if (worker_.joinable()) worker_.join();
    publish_finished(state);
  }
  state.analysis.status.running = false;
}

}  // namespace kosei
