#pragma once
// The topic registry of the native protocol (docs/protocol.md, subscribe):
// what a client can subscribe to now, what is planned, and which topics take
// a rate limit (subscribe max_hz).

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>

#include "asvsim/io/protocol/codec.hpp"

namespace asvsim::service {

struct TopicInfo {
  const char* name;
  bool available;
};
inline constexpr TopicInfo kTopics[] = {
    {"state", true},  {"environment", true}, {"events", true},      {"status", true},  {"laser", true},
    {"sonar_ping", true}, {"sonar_sweep", true}, {"gps", true}, {"move_to", true},
    {"world", true}, {"mission", true},
};

inline const TopicInfo* findTopic(const std::string& name) {
  for (const TopicInfo& t : kTopics)
    if (name == t.name) return &t;
  return nullptr;
}

/// The rate-limited topics, in protocol::kRateLimitedTopics order.
inline constexpr std::size_t kRateTopics = std::size(protocol::kRateLimitedTopics);
inline constexpr int kRateState = 0, kRateLaser = 1, kRateSonarPing = 2, kRateGps = 3;
static_assert(std::string_view(protocol::kRateLimitedTopics[kRateState]) == "state" &&
              std::string_view(protocol::kRateLimitedTopics[kRateLaser]) == "laser" &&
              std::string_view(protocol::kRateLimitedTopics[kRateSonarPing]) == "sonar_ping" &&
              std::string_view(protocol::kRateLimitedTopics[kRateGps]) == "gps");

/// Index of a rate-limited topic in protocol::kRateLimitedTopics, or -1.
inline int rateTopicIndex(const std::string& name) {
  for (std::size_t i = 0; i < kRateTopics; ++i)
    if (name == protocol::kRateLimitedTopics[i]) return static_cast<int>(i);
  return -1;
}

}  // namespace asvsim::service
