#include "study/study_claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "results/tables.h"

namespace mjnav::study {

namespace {

using results::MeanAndStd;
using results::MeanStd;

struct Score {
  bool found = false;
  std::string agent;
  double mean = 0, se = 0, std = 0;
  int seeds = 0;
};

/// An agent's average SR with its standard error: over seeds (std / sqrt(n)) with two or more,
/// else the binomial error of its episodes.
Score AverageSr(const BenchResult* b, const std::function<bool(const std::string&)>& match) {
  Score s;
  if (!b) return s;
  for (const auto& a : b->agents) {
    if (!match(a.agent)) continue;
    const Cell& c = a.cells.at("Average");
    MeanStd st = MeanAndStd(c.sr);
    s.found = true;
    s.agent = a.agent;
    s.mean = st.mean;
    s.std = st.std;
    s.seeds = st.n;
    const double p = st.mean / 100;
    s.se = st.n > 1 ? st.std / std::sqrt(double(st.n)) : 100 * std::sqrt(std::max(0.0, p * (1 - p)) / std::max(1, c.episodes));
    return s;
  }
  return s;
}

std::string Number(double x) {
  char t[32];
  std::snprintf(t, sizeof t, "%.1f", x);
  return t;
}

std::string Describe(const Score& s) {
  return s.agent + " " + Number(s.mean) + (s.seeds > 1 ? " ± " + Number(s.std) : "") + " (SE " + Number(s.se) + ")";
}

enum class Outcome { kHolds, kTie, kFails };

/// Whether "a is ahead of b by at least `margin` SR points" holds, ties (|difference| < 2 SE)
/// or fails; `text` gets the verdict and the numbers.
Outcome Verdict(const Score& a, const Score& b, double margin, std::string* text) {
  const double diff = a.mean - b.mean, se = std::sqrt(a.se * a.se + b.se * b.se);
  const Outcome o = std::fabs(diff) < 2 * se ? Outcome::kTie : diff >= margin && diff > 0 ? Outcome::kHolds : Outcome::kFails;
  *text += std::string(o == Outcome::kHolds ? "holds" : o == Outcome::kTie ? "tie" : "does not hold") + " (difference " +
           Number(diff) + " points, 2 SE = " + Number(2 * se) + ")";
  return o;
}

/// Several comparisons together: holds if all hold, does not hold if one fails, else a tie.
struct Overall {
  bool fails = false, ties = false;
  void Add(Outcome o) {
    fails = fails || o == Outcome::kFails;
    ties = ties || o == Outcome::kTie;
  }
  std::string Text() const { return fails ? "does not hold" : ties ? "tie" : "holds"; }
};

bool IsNeoNav(const std::string& a) { return a == "NeoNav (cpu)" || a == "NeoNav (paper)"; }
/// NeoNav with a goal checker deciding stop (NeoNav+GC, any ablation or input).
bool IsGoalChecked(const std::string& a) { return a.rfind("NeoNav", 0) == 0 && a.find("+GC") != std::string::npos; }
std::function<bool(const std::string&)> StartsWith(const std::string& prefix) {
  return [prefix](const std::string& a) { return a.rfind(prefix, 0) == 0; };
}

}  // namespace

void Claims::Add(const std::string& claim, const std::string& verdict, const std::string& evidence) {
  text += "- **" + claim + "**: " + verdict + ". " + evidence + "\n";
  json.push_back({{"claim", claim}, {"verdict", verdict}, {"evidence", evidence}});
}

Claims TestClaims(const std::vector<BenchResult>& benches, const StudySpec& spec) {
  const std::string main = spec.splits.front().name;
  auto find = [&](const std::string& suite, const std::string& stop, const std::string& split) -> const BenchResult* {
    for (const auto& b : benches)
      if (b.job.suite == suite && b.job.stop == stop && b.job.split == split) return &b;
    return nullptr;
  };
  Claims c;
  for (const char* stop : {"on", "off"}) {
    const BenchResult* b = find("cross-scene", stop, main);
    Score neo = AverageSr(b, IsNeoNav);
    const std::string claim = std::string("NeoNav ahead of every baseline by >= 5 SR points, cross-scene, stop ") + stop;
    if (!neo.found) {
      c.Add(claim, "not tested", "the study has no such bench with NeoNav");
      continue;
    }
    Overall all;
    bool any = false;
    std::string evidence = Describe(neo) + " against";
    for (const auto& a : b->agents) {
      if (!a.baseline) continue;
      Score base = AverageSr(b, [&](const std::string& n) { return n == a.agent; });
      evidence += std::string(any ? ";" : "") + " " + Describe(base) + ": ";
      all.Add(Verdict(neo, base, 5, &evidence));
      any = true;
    }
    c.Add(claim, any ? all.Text() : "not tested", any ? evidence : "no baseline in the bench");
  }
  {
    const BenchResult* off = find("cross-scene", "off", main);
    Score neo = AverageSr(off, IsNeoNav), nomop = AverageSr(off, StartsWith("NeoNav-NoMoP")),
          nogen = AverageSr(off, StartsWith("NeoNav-NoGen")), front = AverageSr(off, StartsWith("NeoNav-FrontView"));
    if (neo.found && nomop.found && nogen.found && front.found) {
      Overall all;
      std::string e = Describe(neo) + " > " + Describe(nomop) + ": ";
      all.Add(Verdict(neo, nomop, 0, &e));
      e += "; " + Describe(nomop) + " > " + Describe(nogen) + ": ";
      all.Add(Verdict(nomop, nogen, 0, &e));
      e += "; " + Describe(nomop) + " > " + Describe(front) + ": ";
      all.Add(Verdict(nomop, front, 0, &e));
      c.Add("NeoNav > NoMoP > NoGen, FrontView (cross-scene, stop off)", all.Text(), e);
    } else {
      c.Add("NeoNav > NoMoP > NoGen, FrontView (cross-scene, stop off)", "not tested", "the bench lacks one of the four");
    }
    Score rgb = AverageSr(off, StartsWith("NeoNav (RGB,"));
    if (neo.found && rgb.found) {
      std::string e = Describe(neo) + " against " + Describe(rgb) + ": ";
      Overall all;
      all.Add(Verdict(neo, rgb, 0, &e));
      c.Add("Depth > RGB (NeoNav, cross-scene, stop off)", all.Text(), e);
    } else {
      c.Add("Depth > RGB (NeoNav, cross-scene, stop off)", "not tested", "the bench lacks NeoNav or NeoNav (RGB)");
    }
  }
  {
    std::vector<const BenchResult*> scaling;
    for (const auto& b : benches)
      if (b.job.suite == "cross-scene" && b.job.stop == "off") scaling.push_back(&b);
    std::sort(scaling.begin(), scaling.end(), [](const BenchResult* x, const BenchResult* y) { return x->job.train_scenes > y->job.train_scenes; });
    const std::string claim = "Graceful loss with fewer training scenes (NeoNav, cross-scene, stop off)";
    std::vector<Score> sr, random;
    for (const auto* b : scaling) {
      sr.push_back(AverageSr(b, IsNeoNav));
      random.push_back(AverageSr(b, [](const std::string& a) { return a == "Random Walk"; }));
    }
    if (scaling.size() >= 2 && std::all_of(sr.begin(), sr.end(), [](const Score& s) { return s.found; })) {
      // Graceful: never a drop beyond two standard errors from one size to the next larger one
      // reversed, and the fewest houses keep at least 2/3 of the SR of the most (paper: 35.1 / 47.9 = 0.73).
      bool holds = sr.back().mean >= 2.0 / 3.0 * sr.front().mean;
      std::string e;
      for (size_t k = 0; k < sr.size(); ++k) {
        e += Houses(scaling[k]->job.train_scenes) + ": " + Number(sr[k].mean) + (k + 1 < sr.size() ? ", " : "");
        if (k > 0 && sr[k].mean > sr[k - 1].mean + 2 * std::sqrt(sr[k].se * sr[k].se + sr[k - 1].se * sr[k - 1].se)) holds = false;
      }
      char ratio[64];
      std::snprintf(ratio, sizeof ratio, "; fewest / most = %.2f (>= 0.67 asked; paper 0.73)", sr.front().mean > 0 ? sr.back().mean / sr.front().mean : 0.0);
      e += ratio;
      // And still ahead of the random walk with the fewest houses (a loss to chance is not graceful).
      if (random.back().found) {
        e += "; with " + Houses(scaling.back()->job.train_scenes) + " against " + Describe(random.back()) + ": ";
        if (Verdict(sr.back(), random.back(), 0, &e) != Outcome::kHolds) holds = false;
      }
      c.Add(claim, holds ? "holds" : "does not hold", e);
    } else {
      c.Add(claim, "not tested", "needs NeoNav benched cross-scene, stop off, on two or more splits");
    }
  }
  {
    // The stop claims, for the paper's recipe and for each variant that adds a goal checker
    // (docs/PROTOCOL.md, "The goal checker"), each claim naming the row it was tested on.
    const BenchResult* on = find("cross-scene", "on", main);
    const BenchResult* target_on = find("cross-target", "on", main);
    auto is_random = [](const std::string& a) { return a == "Random Walk"; };
    std::vector<std::string> variants;
    if (on)
      for (const auto& a : on->agents) {
        const bool listed = std::find(variants.begin(), variants.end(), a.agent) != variants.end();
        if ((IsNeoNav(a.agent) || IsGoalChecked(a.agent)) && !listed) variants.push_back(a.agent);
      }
    Score random = AverageSr(on, is_random), random_target = AverageSr(target_on, is_random);
    for (const std::string& v : variants) {
      auto is_v = [&](const std::string& a) { return a == v; };
      Score neo = AverageSr(on, is_v);
      if (!neo.found || !random.found) continue;
      c.Add(v + " with stop at least 3x the random walk's SR (cross-scene)",
            neo.mean >= 3 * random.mean ? "holds" : "does not hold", Describe(neo) + " against " + Describe(random));
      for (const auto& a : on->agents)
        if (a.agent == v) {
          MeanStd p = MeanAndStd(a.cells.at("Average").precision);
          c.Add(v + "'s stop precision at least 50% (cross-scene)", !std::isnan(p.mean) && p.mean >= 0.5 ? "holds" : "does not hold",
                "stop precision " + (std::isnan(p.mean) ? std::string("undefined (no stop issued)") : Number(100 * p.mean) + "%"));
        }
      Score neo_target = AverageSr(target_on, is_v);
      if (neo_target.found && random_target.found)
        c.Add(v + " with stop at least 3x the random walk's SR (cross-target)",
              neo_target.mean >= 3 * random_target.mean ? "holds" : "does not hold",
              Describe(neo_target) + " against " + Describe(random_target));
    }
  }
  return c;
}

}  // namespace mjnav::study
