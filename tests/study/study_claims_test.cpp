// The study's claims on hand-made scores (study/study_claims.h): a claim holds, ties or does not
// hold by its numbers, and "every baseline" means every agent whose registry row says it is one,
// whatever its display name.

#include <catch2/catch.hpp>

#include "study/study_claims.h"

using namespace mjnav;
using namespace mjnav::study;

namespace {

/// An agent's average SR (%) for each seed, over `episodes` episodes per seed.
AgentResult Agent(const std::string& name, std::vector<double> sr, bool baseline = false, int episodes = 1000) {
  AgentResult a;
  a.agent = name;
  a.baseline = baseline;
  a.seeds = int(sr.size());
  Cell& c = a.cells["Average"];
  c.sr = sr;
  c.spl = sr;
  c.precision.assign(sr.size(), 0.5);
  c.recall.assign(sr.size(), 0.5);
  c.episodes = episodes;
  return a;
}

BenchResult Bench(const std::string& stop, std::vector<AgentResult> agents) {
  BenchResult b;
  b.job.suite = "cross-scene";
  b.job.stop = stop;
  b.job.split = "main";
  b.job.train_scenes = 6;
  b.groups = {"Average"};
  b.agents = std::move(agents);
  return b;
}

StudySpec Spec() {
  StudySpec s;
  s.name = "claims";
  s.splits.push_back(SplitSpec{"main", 6, 2, 5, ""});
  return s;
}

/// The verdict of the claim that starts with `claim`.
std::string VerdictOf(const Claims& c, const std::string& claim) {
  for (const auto& j : c.json)
    if (j.at("claim").get<std::string>().rfind(claim, 0) == 0) return j.at("verdict").get<std::string>();
  return "(no such claim)";
}

const char* kAhead = "NeoNav ahead of every baseline by >= 5 SR points, cross-scene, stop on";

}  // namespace

TEST_CASE("NeoNav ahead of every baseline: holds, ties and does not hold by the numbers") {
  // Three seeds each: the standard error is std / sqrt(3).
  const AgentResult neo = Agent("NeoNav (cpu)", {40, 41, 42});
  SECTION("holds: 20 points ahead of each, well beyond two standard errors") {
    const Claims c = TestClaims({Bench("on", {neo, Agent("TD-A3C (cpu)", {20, 21, 22}, true),
                                             Agent("I2A (cpu)", {19, 20, 21}, true)})},
                                Spec());
    CHECK(VerdictOf(c, kAhead) == "holds");
  }
  SECTION("a tie: 1 point apart, under two standard errors") {
    const Claims c = TestClaims({Bench("on", {neo, Agent("TD-A3C (cpu)", {30, 40, 50}, true)})}, Spec());
    CHECK(VerdictOf(c, kAhead) == "tie");
  }
  SECTION("does not hold: one baseline is ahead") {
    const Claims c = TestClaims({Bench("on", {neo, Agent("TD-A3C (cpu)", {20, 21, 22}, true),
                                             Agent("Gated-LSTM-A3C (cpu)", {60, 61, 62}, true)})},
                                Spec());
    CHECK(VerdictOf(c, kAhead) == "does not hold");
  }
  SECTION("ahead but by less than the 5-point margin: does not hold") {
    const Claims c = TestClaims({Bench("on", {neo, Agent("TD-A3C (cpu)", {37.5, 38, 38.5}, true)})}, Spec());
    CHECK(VerdictOf(c, kAhead) == "does not hold");
  }
}

TEST_CASE("the baselines of the claim are the registry's, not names that look like one") {
  const AgentResult neo = Agent("NeoNav (cpu)", {40, 41, 42});
  // A baseline with a name no prefix rule knew is compared; an agent named like a baseline but
  // not one (here the oracle's role) is not.
  const Claims c = TestClaims({Bench("on", {neo, Agent("My-A3C (cpu)", {60, 61, 62}, true),
                                           Agent("TD-A3C lookalike", {90, 90, 90}, false)})},
                              Spec());
  CHECK(VerdictOf(c, kAhead) == "does not hold");
  const std::string evidence = [&] {
    for (const auto& j : c.json)
      if (j.at("claim") == kAhead) return j.at("evidence").get<std::string>();
    return std::string();
  }();
  CHECK(evidence.find("My-A3C (cpu)") != std::string::npos);
  CHECK(evidence.find("lookalike") == std::string::npos);
  // No baseline at all: not tested, never a verdict on nothing.
  const Claims none = TestClaims({Bench("on", {neo, Agent("Random Walk", {5, 5, 5})})}, Spec());
  CHECK(VerdictOf(none, kAhead) == "not tested");
}

TEST_CASE("the stop claim against the random walk holds or not by the 3x rule") {
  const AgentResult random = Agent("Random Walk", {4}, false, 1000);
  const Claims holds = TestClaims({Bench("on", {random, Agent("NeoNav (cpu)", {13})})}, Spec());
  CHECK(VerdictOf(holds, "NeoNav (cpu) with stop at least 3x") == "holds");
  const Claims fails = TestClaims({Bench("on", {random, Agent("NeoNav (cpu)", {11})})}, Spec());
  CHECK(VerdictOf(fails, "NeoNav (cpu) with stop at least 3x") == "does not hold");
}
