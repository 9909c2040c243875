#include "evaluator/mpi_pool/poll_pace.hpp"

#include <algorithm>

namespace eros::evaluator::mpi {

void PollPace::episode_took(double wall_ms) {
  if (!(wall_ms >= 0)) return;
  episode_ms_ = episode_ms_ == 0 ? wall_ms : 0.8 * episode_ms_ + 0.2 * wall_ms;
}

std::chrono::microseconds PollPace::next(Need need, Clock::time_point now) {
  switch (need) {
    case Need::urgent:
      return kFast;
    case Need::busy: {
      const auto quarter = std::chrono::microseconds(static_cast<long long>(episode_ms_ * 250.0));
      return std::clamp(quarter, kFast, kSlowest);
    }
    case Need::idle:
      if (now - last_activity_ < kIdleFast) return kFast;
      idle_interval_ = std::min(idle_interval_ * 2, kSlowest);
      return idle_interval_;
  }
  return kFast;
}

}  // namespace eros::evaluator::mpi
