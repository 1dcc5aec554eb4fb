// Published signal snapshots: the SignalWatch triple buffer, and the Runtime's list of watches.
// publish() and rebind() run on the loop thread between ticks and allocate nothing while the
// watched signals keep their types and sizes.
#include <algorithm>
#include <cstddef>
#include <utility>

#include "sot/error.hpp"
#include "sot/runtime.hpp"

namespace sot {

std::vector<SignalWatch::Target> SignalWatch::split(const std::vector<std::string>& paths) {
  std::vector<Target> targets;
  targets.reserve(paths.size());
  for (const std::string& path : paths) {
    // Split like Pool::signal() does; resolve() reports a malformed path in its words.
    const std::size_t dot = path.find('.');
    if (dot == std::string::npos) {
      targets.push_back({path, std::string()});
    } else {
      targets.push_back({path.substr(0, dot), path.substr(dot + 1)});
    }
  }
  return targets;
}

SignalWatch::SignalWatch(std::vector<std::string> paths)
    : paths_(std::move(paths)), targets_(split(paths_)), bound_(paths_.size(), nullptr) {}

void SignalWatch::resolve(const Graph& graph) {
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    try {
      bound_[i] = &graph.pool.signal(paths_[i]);
    } catch (const Error& e) {
      throw Error(e.code(), "Runtime::watch: signal '" + paths_[i] + "' in graph '" + graph.name +
                                "': " + e.what());
    }
  }
  // Nobody reads the watch yet: size all three buffers from the current values, so that the
  // loop's copies are made in place from the first one on.
  for (SignalSnapshot& b : buffers_) {
    b.values.assign(paths_.size(), Value());
    b.present.assign(paths_.size(), true);
    for (std::size_t i = 0; i < paths_.size(); ++i) bound_[i]->copyValueTo(b.values[i]);
  }
}

void SignalWatch::rebind(const Graph& graph) noexcept {
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Entity* entity = graph.pool.find(targets_[i].entity);
    bound_[i] = entity != nullptr ? entity->findSignal(targets_[i].signal) : nullptr;
  }
}

void SignalWatch::publish(std::int64_t tick, double time) noexcept {
  SignalSnapshot& b = buffers_[back_];
  std::uint64_t reallocated = 0;
  for (std::size_t i = 0; i < bound_.size(); ++i) {
    Value& slot = b.values[i];
    const SignalBase* signal = bound_[i];
    b.present[i] = signal != nullptr;
    if (signal != nullptr ? !signal->copyValueTo(slot) : !slot.assignInPlace(Value())) {
      ++reallocated;
    }
  }
  const std::uint64_t sequence = ++published_;
  b.tick = tick;
  b.time = time;
  b.sequence = sequence;
  // Release the filled buffer, acquire the one a reader gave back (its reads are over).
  back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  latestTick_.store(tick, std::memory_order_release);
  latestSequence_.store(sequence, std::memory_order_release);
  if (reallocated != 0) reallocations_.fetch_add(reallocated, std::memory_order_relaxed);
}

void SignalWatch::read(SignalSnapshot& out) const {
  std::lock_guard<std::mutex> lock(readers_);
  if ((middle_.load(std::memory_order_relaxed) & kFresh) != 0) {
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
  }
  const SignalSnapshot& f = buffers_[front_];
  out.tick = f.tick;
  out.time = f.time;
  out.sequence = f.sequence;
  out.values.resize(f.values.size());
  for (std::size_t i = 0; i < f.values.size(); ++i) out.values[i].assignInPlace(f.values[i]);
  out.present = f.present;
}

SignalSnapshot SignalWatch::read() const {
  SignalSnapshot out;
  read(out);
  return out;
}

std::shared_ptr<const SignalWatch> Runtime::watch(const std::vector<std::string>& signals) {
  // Built here, off the loop; only the lookups and the first copies run in the request.
  std::shared_ptr<SignalWatch> w(new SignalWatch(signals));
  execute([&](Graph& graph) {
    w->resolve(graph);
    pruneWatches();
    watches_.push_back(w);
    w->publish(tick_, static_cast<double>(tick_) * period_);
  });
  return w;
}

bool Runtime::unwatch(const std::shared_ptr<const SignalWatch>& watch) {
  return execute([&](Graph&) {
    const auto it = std::find(watches_.begin(), watches_.end(), watch);
    const bool found = it != watches_.end();
    // The caller still holds `watch`: erasing it frees nothing on the loop thread.
    if (found) watches_.erase(it);
    pruneWatches();
    return found;
  });
}

void Runtime::pruneWatches() {
  watches_.erase(
      std::remove_if(watches_.begin(), watches_.end(),
                     [](const std::shared_ptr<SignalWatch>& w) { return w.use_count() == 1; }),
      watches_.end());
}

void Runtime::publishWatches() noexcept {
  const double time = static_cast<double>(tick_) * period_;
  // Entities leave the graph only through its pool, which counts every change, and their
  // signals come and go (a SOT's push and remove) with the pool counting those too: look the
  // signals up again only after one (or after a graph replacement).
  const std::uint64_t generation = graph_->pool.generation();
  const std::uint64_t signalChanges = graph_->pool.signalChanges();
  watchesStale_ =
      watchesStale_ || generation != boundGeneration_ || signalChanges != boundSignalChanges_;
  boundGeneration_ = generation;
  boundSignalChanges_ = signalChanges;
  for (const std::shared_ptr<SignalWatch>& w : watches_) {
    // Only the runtime holds it, so nobody can read it any more. Freeing it here would be heap
    // work on the tick path: pruneWatches() drops it in the next watch request.
    if (w.use_count() == 1) continue;
    if (watchesStale_) w->rebind(*graph_);
    w->publish(tick_, time);
  }
  watchesStale_ = false;
}

}  // namespace sot
