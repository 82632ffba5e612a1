// After a stop: a short grace in which a long run turns what it found into its result.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "beams/run_control.hpp"

namespace beams::search::detail {

/// The run control of the work that turns what a stopped run found into its result (ranking
/// the candidates scored, the front of the families ranked): `outer` without its stop flag,
/// stopping instead `grace` after construction, so that a stop returns promptly and still
/// with a result. Not copyable; control() refers to this object.
class finishing_control {
 public:
  explicit finishing_control(const run_control& outer,
                             std::chrono::milliseconds grace = std::chrono::milliseconds(300))
      : control_(outer) {
    control_.stop = &stop_;
    thread_ = std::thread([this, grace] {
      std::unique_lock lock(mutex_);
      if (!wake_.wait_for(lock, grace, [this] { return ended_; })) stop_.store(true);
    });
  }
  ~finishing_control() {
    {
      const std::lock_guard lock(mutex_);
      ended_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  finishing_control(const finishing_control&) = delete;
  finishing_control& operator=(const finishing_control&) = delete;

  const run_control& control() const { return control_; }

 private:
  run_control control_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool ended_ = false;
  std::thread thread_;
};

}  // namespace beams::search::detail
