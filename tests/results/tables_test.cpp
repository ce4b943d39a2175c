// Tables in the paper's layout, in every format the bench writes.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "results/tables.h"

namespace mjnav::results {
namespace {

/// Scores with SPL in actions `spl` and metric SPL half of it.
std::map<std::string, benchmark::Scores> Run(double sr, double spl) {
  benchmark::Scores s;
  s.episodes = 10;
  s.success_rate = sr;
  s.spl_actions = spl;
  s.spl_metric = spl / 2;
  return {{"Table", s}, {"[2,3]", s}, {"Average", s}};
}

}  // namespace

TEST_CASE("a run's table reads as the paper prints it: SR / SPL in actions in percent, Random Walk, Avg.", "[results]") {
  std::vector<AgentScores> agents = {{"random", {Run(0.199, 0.059)}}, {"NeoNav (cpu)", {Run(0.5, 0.2), Run(0.3, 0.1)}}};
  auto tables = PaperTables(agents, {"Table", "[2,3]"}, "Cross-scene, stop on", false);
  REQUIRE(tables.size() == 2);
  // Which SPL each table holds is in its caption and its note.
  CHECK(tables[0].caption == "Cross-scene, stop on: SR / SPL in actions");
  CHECK(tables[0].note.find("SPL in actions, the paper's: L = fewest actions") != std::string::npos);
  CHECK(tables[1].caption == "Cross-scene, stop on: metric SPL");
  CHECK(tables[1].note.find("metric SPL, Habitat's: L = geodesic metres") != std::string::npos);
  CHECK(tables[1].rows[0] == std::vector<std::string>{"Random Walk", "2.9", "2.9", "2.9"});
  CHECK(tables[0].header == std::vector<std::string>{"", "Table", "[2,3]", "Avg."});
  CHECK(tables[0].rows[0] == std::vector<std::string>{"Random Walk", "19.9 / 5.9", "19.9 / 5.9", "19.9 / 5.9"});
  // Two seeds: mean and standard deviation, with a real plus-minus sign.
  CHECK(tables[0].rows[1][0] == "NeoNav (cpu) (2 seeds)");
  CHECK(tables[0].rows[1][3] == "40.0 \u00b1 14.1 / 15.0 \u00b1 7.1");
  const std::string md = MarkdownTables(tables);
  CHECK(md.find("| agent | Table | \\[2,3\\] | Avg. |") != std::string::npos);  // Markdown text: no link
  CHECK(md.find("| Random Walk | 19.9 / 5.9 |") != std::string::npos);
  CHECK(md.find("mean \u00b1 standard deviation over training seeds") != std::string::npos);

  const std::string tex = LatexTables(tables);
  CHECK(tex.find("\\toprule") != std::string::npos);
  CHECK(tex.find("40.0 $\\pm$ 14.1 / 15.0 $\\pm$ 7.1") != std::string::npos);
  CHECK(tex.find(" & {[}2,3] & Avg. \\\\") != std::string::npos);
  CHECK(tex.find("success rate (\\%) / SPL in actions") != std::string::npos);
  CHECK(tex.find("\\begin{tabular}{lccc}") != std::string::npos);

  // Names from the inputs (an agent's mjnav_name, a group) reach every format as plain text.
  std::vector<AgentScores> hostile = {{"\\input{/etc/passwd}\n| x | [y](javascript:z) \"q\",=1", {Run(0.5, 0.25)}}};
  auto bad = PaperTables(hostile, {"Table"}, "x", false);
  const std::string bad_tex = LatexTables(bad);
  CHECK(bad_tex.find("\\input") == std::string::npos);
  CHECK(bad_tex.find("\\textbackslash{}input\\{/etc/passwd\\}\\textbackslash{}n") != std::string::npos);
  const std::string bad_md = MarkdownTables(bad);
  CHECK(bad_md.find("| \\\\input{/etc/passwd}\\\\n\\| x \\| \\[y\\](javascript:z) \"q\",=1 |") != std::string::npos);
  const std::string csv = CsvTable(hostile, {"Table"});
  CHECK(csv.find("\n\"\\input{/etc/passwd}\\n| x | [y](javascript:z) \"\"q\"\",=1\",\"Table\",1,") != std::string::npos);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 3);  // the header and two groups, one line each
  // One unit for every rate, in the column's name: SR 0.5, SPL in actions 0.25, metric 0.125.
  CHECK(csv.rfind("agent,group,seeds,sr_fraction_mean,sr_fraction_std,spl_actions_fraction_mean,", 0) == 0);
  CHECK(csv.find(",\"Table\",1,0.5000,0.0000,0.2500,0.0000,0.1250,0.0000,") != std::string::npos);

  agents[0].agent = "a <b> & c";
  const std::string html = HtmlTables(PaperTables(agents, {"Table"}, "x", false));
  CHECK(html.find("<th>a &lt;b&gt; &amp; c</th>") != std::string::npos);
  CHECK(html.find("<caption>x: SR / SPL in actions</caption>") != std::string::npos);
}

TEST_CASE("the semantic suite is tabled as the paper does: success rate, then SPL apart", "[results]") {
  auto tables = PaperTables({{"random", {Run(0.25, 0.125)}}}, {"Table"}, "Semantic, stop on", true);
  REQUIRE(tables.size() == 3);
  CHECK(tables[0].caption == "Semantic, stop on: success rate");
  CHECK(tables[0].rows[0] == std::vector<std::string>{"Random Walk", "25.0", "25.0"});
  CHECK(tables[1].caption == "Semantic, stop on: SPL in actions");
  CHECK(tables[1].rows[0] == std::vector<std::string>{"Random Walk", "12.5", "12.5"});
  CHECK(tables[2].caption == "Semantic, stop on: metric SPL");
  CHECK(tables[2].rows[0] == std::vector<std::string>{"Random Walk", "6.2", "6.2"});
}

}  // namespace mjnav::results

namespace mjnav::results {

TEST_CASE("the stop table and scores.json: precision and recall over seeds, undefined ones left out", "[results]") {
  auto run = [](int stops, int inside, int reached) {
    benchmark::Scores s;
    s.episodes = 10;
    s.stops = stops;
    s.reached = reached;
    s.stop_precision = stops ? double(inside) / stops : std::nan("");
    s.stop_recall = reached ? double(inside) / reached : std::nan("");
    return std::map<std::string, benchmark::Scores>{{"Average", s}};
  };
  std::vector<AgentScores> agents = {{"NeoNav (cpu)", {run(4, 2, 8), run(0, 0, 5)}}, {"random", {run(10, 1, 2)}}};
  const TextTable t = StopTable(agents, "how they stop");
  CHECK(t.header == std::vector<std::string>{"", "stops (% of episodes)", "stop precision (%)", "stop recall (%)"});
  // Precision of the seed that never stopped is undefined: the mean is the other seed's.
  CHECK(t.rows[0] == std::vector<std::string>{"NeoNav (cpu) (2 seeds)", "20.0 \u00b1 28.3", "50.0 \u00b1 0.0", "12.5 \u00b1 17.7"});
  CHECK(t.rows[1] == std::vector<std::string>{"Random Walk", "100.0", "10.0", "50.0"});
  const Json j = ScoresJson(agents, {});
  CHECK(j["groups"] == Json::array({"Average"}));
  CHECK(j["agents"][0]["runs"][1]["Average"]["stop_precision"].is_null());
  CHECK(j["agents"][0]["runs"][0]["Average"]["stop_recall"] == 0.25);
  CHECK(j["agents"][1]["agent"] == "Random Walk");
  CHECK(j["units"] == kScoreUnits);
}

}  // namespace mjnav::results
