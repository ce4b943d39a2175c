#pragma once
// The paper's claims tested on a study's scores (NeoNav ahead of every baseline, the ablation
// order, depth over RGB, graceful loss with fewer houses, stopping well): each holds, ties (a
// difference under two standard errors) or does not hold, with its numbers.

#include <string>
#include <vector>

#include "core/json_io.h"
#include "study/bench_scores.h"
#include "study/study_spec.h"

namespace mjnav::study {

struct Claims {
  std::string text;  ///< Markdown, one item per claim
  Json json = Json::array();  ///< [{claim, verdict, evidence}]
  void Add(const std::string& claim, const std::string& verdict, const std::string& evidence);
};

Claims TestClaims(const std::vector<BenchResult>& benches, const StudySpec& spec);

}  // namespace mjnav::study
