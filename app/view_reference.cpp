// The viewer's background reference job (see view_reference.h).
#include "app/view_reference.h"

#include <chrono>

namespace specula::app {

ReferenceJob::~ReferenceJob() {
  cancel();
  join();
}

void ReferenceJob::join() {
  if (mThread.joinable()) mThread.join();
}

void ReferenceJob::cancel() { mCancel.store(true); }

void ReferenceJob::start(const Scene& scene, const View& view, int depth, Image render) {
  cancel();
  join();
  {
    std::lock_guard<std::mutex> lock(mMutex);
    mOutcome.reset();
  }
  mCancel.store(false);
  mProgress.store(0.0f);
  mRunning.store(true);
  // The job owns a copy of the scene: the viewer may animate, edit or replace its own meanwhile.
  mThread = std::thread([this, copy = scene, view, depth, render = std::move(render)]() mutable {
    ReferenceOutcome outcome;
    const auto start = std::chrono::steady_clock::now();
    auto tracer = ReferenceTracer::create(copy);
    if (!tracer) {
      outcome.error = tracer.error().message;
    } else {
      ReferenceSettings settings;
      settings.width = render.width();
      settings.height = render.height();
      settings.depth = depth;
      settings.progress = [this](float f) { mProgress.store(f); };
      settings.cancel = &mCancel;
      auto traced = (*tracer)->render(view, settings);
      if (!traced) {
        outcome.error = mCancel.load() ? "cancelled" : traced.error().message;
      } else {
        const Image mask = traced->mask.toImage();
        auto comparison = compareImages(render, traced->image, &mask);
        auto difference = differenceImage(render, traced->image);
        if (!comparison || !difference) {
          outcome.error = !comparison ? comparison.error().message : difference.error().message;
        } else {
          outcome.comparison = *comparison;
          outcome.difference = std::move(difference).value();
          outcome.reference = std::move(traced->image);
          outcome.mask = mask;
          outcome.view = view;
          outcome.depth = depth;
          outcome.time = copy.time;
          outcome.render = std::move(render);
        }
      }
    }
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard<std::mutex> lock(mMutex);
      mOutcome = std::move(outcome);
    }
    mProgress.store(1.0f);
    mRunning.store(false);
  });
}

std::optional<ReferenceOutcome> ReferenceJob::takeOutcome() {
  std::lock_guard<std::mutex> lock(mMutex);
  std::optional<ReferenceOutcome> out = std::move(mOutcome);
  mOutcome.reset();
  return out;  // the finished thread is joined by the next start() or the destructor
}

}  // namespace specula::app
