#pragma once
// One episode record against another, field by field (Catch2 CHECKs): the task, the actions and
// states, the outcome, and the doubles bit for bit.

#include <cstring>

#include <catch2/catch.hpp>

#include "benchmark/episodes.h"

namespace mjnav::testing {

inline void CheckSameEpisode(const benchmark::EpisodeResult& got, const benchmark::EpisodeResult& want) {
  CHECK(got.task.start == want.task.start);
  CHECK(got.task.target == want.task.target);
  CHECK(got.task.group == want.task.group);
  CHECK(got.task.goal_label == want.task.goal_label);
  CHECK(got.actions == want.actions);
  CHECK(got.states == want.states);
  CHECK(got.success == want.success);
  CHECK(got.stopped == want.stopped);
  CHECK(got.reached == want.reached);
  CHECK(got.collisions == want.collisions);
  CHECK(std::memcmp(&got.path_m, &want.path_m, sizeof(double)) == 0);
  CHECK(std::memcmp(&got.geodesic_m, &want.geodesic_m, sizeof(double)) == 0);
  CHECK(got.shortest_actions == want.shortest_actions);
}

}  // namespace mjnav::testing
