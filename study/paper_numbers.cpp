#include "study/paper_numbers.h"

namespace mjnav::study {

namespace {

const std::vector<std::string> kCategories = {"Table", "Exit", "Couch", "Refrigerator", "Sink", "Avg."};

PaperTable CrossSceneStopOn() {
  PaperTable t{"tab:diffscene (novel AVD scenes, with stop)", kCategories, {}};
  t.Add("Random Walk", {"4.0 / 2.7", "4.6 / 3.1", "3.4 / 2.1", "3.2 / 2.1", "3.6 / 2.7", "3.8 / 2.7"});
  t.Add("TD-A3C-U", {"5.3 ± 0.6 / 2.4 ± 0.3", "6.7 ± 0.4 / 4.2 ± 0.2", "4.3 ± 0.4 / 2.5 ± 0.2",
                        "5.6 ± 0.3 / 2.7 ± 0.2", "7.1 ± 0.5 / 3.6 ± 0.2", "5.8 / 3.1"});
  t.Add("TD-A3C", {"12.4 ± 2.1 / 1.5 ± 0.6", "23.0 ± 1.6 / 2.8 ± 0.5", "15.0 ± 1.9 / 1.7 ± 0.2",
                      "7.2 ± 1.1 / 1.1 ± 0.2", "13.4 ± 1.4 / 1.7 ± 0.3", "14.2 / 1.8"});
  t.Add("Gated-LSTM-A3C", {"6.5 ± 0.7 / 1.3 ± 0.3", "16.2 ± 0.8 / 4.0 ± 0.2", "8.0 ± 0.5 / 1.2 ± 0.3",
                              "14.3 ± 0.7 / 3.3 ± 0.4", "6.5 ± 0.5 / 0.9 ± 0.2", "10.3 / 2.1"});
  t.Add("I2A", {"10.6 ± 1.1 / 1.3 ± 0.3", "21.7 ± 1.3 / 2.2 ± 0.4", "14.3 ± 0.9 / 2.1 ± 0.3",
                   "8.9 ± 0.7 / 2.3 ± 0.3", "11.2 ± 0.9 / 1.6 ± 0.3", "13.3 / 1.9"});
  t.Add("Ours", {"12.1 ± 1.3 / 3.4 ± 0.8", "30.4 ± 1.6 / 8.4 ± 0.9", "11.0 ± 1.1 / 2.9 ± 0.9",
                    "35.0 ± 1.4 / 11.9 ± 1.0", "11.0 ± 0.9 / 2.7 ± 0.4", "19.9 / 5.9"});
  return t;
}

PaperTable CrossSceneStopOff() {
  PaperTable t{"tab:simplercase (novel AVD scenes, without stop); RGB baselines from tab:rgb", kCategories, {}};
  t.Add("Random Walk", {"34.8 / 12.9", "29.0 / 11.3", "29.8 / 10.8", "27.4 / 10.7", "23.0 / 10.2", "28.8 / 11.2"});
  t.Add("TD-A3C-U", {"39.7 ± 4.4 / 13.1 ± 2.6", "29.3 ± 4.3 / 10.9 ± 2.1", "30.1 ± 4.1 / 9.9 ± 2.0",
                        "28.4 ± 3.3 / 10.1 ± 1.7", "22.9 ± 3.0 / 9.7 ± 1.9", "30.1 / 10.7"});
  t.Add("TD-A3C", {"45.8 ± 5.3 / 5.8 ± 1.7", "37.6 ± 3.6 / 6.3 ± 1.4", "37.2 ± 4.0 / 5.0 ± 1.3",
                      "16.8 ± 3.2 / 4.4 ± 1.0", "23.4 ± 3.7 / 4.7 ± 1.9", "32.2 / 5.2"});
  t.Add("Gated-LSTM-A3C", {"31.0 ± 3.3 / 8.6 ± 1.0", "31.1 ± 2.7 / 13.7 ± 1.5", "25.3 ± 2.3 / 5.8 ± 1.1",
                              "31.4 ± 2.9 / 12.9 ± 1.9", "23.0 ± 2.4 / 8.3 ± 1.0", "28.4 / 9.9"});
  t.Add("I2A", {"40.6 ± 4.2 / 6.7 ± 2.1", "37.3 ± 3.6 / 6.9 ± 2.0", "35.9 ± 3.3 / 6.3 ± 1.7",
                   "17.3 ± 3.1 / 5.6 ± 1.2", "20.1 ± 3.0 / 6.3 ± 1.4", "30.2 / 6.4"});
  t.Add("Ours", {"57.6 ± 4.5 / 32.6 ± 2.9", "52.4 ± 4.1 / 23.9 ± 2.7", "43.4 ± 3.9 / 21.1 ± 2.1",
                    "46.4 ± 3.4 / 24.3 ± 1.9", "38.8 ± 3.3 / 25.8 ± 1.7", "47.7 / 25.5"});
  t.Add("Ours-FrontView", {"49.9 ± 4.1 / 24.3 ± 1.6", "40.6 ± 3.9 / 13.4 ± 1.2", "38.1 ± 4.0 / 16.1 ± 1.5",
                              "28.7 ± 3.4 / 12.1 ± 1.3", "28.1 ± 3.5 / 11.9 ± 2.1", "37.1 / 15.6"});
  t.Add("Ours-NoGen", {"43.6 ± 2.1 / 28.6 ± 0.9", "34.3 ± 2.3 / 19.4 ± 0.7", "31.7 ± 1.9 / 18.4 ± 0.7",
                          "37.7 ± 2.0 / 20.1 ± 1.1", "26.8 ± 2.6 / 22.0 ± 1.5", "34.8 / 21.7"});
  t.Add("Ours-NoMoP", {"50.7 ± 5.3 / 28.2 ± 3.6", "49.9 ± 4.2 / 22.8 ± 3.1", "42.9 ± 4.3 / 20.4 ± 2.9",
                          "34.4 ± 3.9 / 19.9 ± 2.0", "23.7 ± 3.7 / 17.2 ± 2.1", "40.3 / 21.7"});
  t.Add("Ours (RGB)", {"48.4 ± 4.9 / 25.7 ± 3.1", "32.4 ± 3.1 / 16.7 ± 2.0", "28.7 ± 2.7 / 16.8 ± 1.4",
                          "37.9 ± 4.5 / 18.8 ± 2.9", "38.2 ± 2.3 / 26.4 ± 1.1", "37.1 / 20.9"});
  t.Add("Ours (RGBD)", {"59.6 ± 4.3 / 36.8 ± 3.0", "38.4 ± 4.4 / 18.5 ± 2.9", "31.5 ± 3.7 / 17.8 ± 1.6",
                           "43.5 ± 4.1 / 15.3 ± 2.4", "37.8 ± 3.2 / 21.7 ± 2.0", "42.2 / 22.0"});
  t.Add("TD-A3C-U (RGB)", {"38.8 / 12.1", "27.6 / 9.4", "29.5 / 9.3", "26.3 / 9.4", "21.1 / 8.1", "28.7 / 9.7"});
  t.Add("TD-A3C (RGB)", {"40.8 / 3.4", "29.6 / 2.7", "27.5 / 3.1", "21.3 / 2.1", "27.1 / 1.7", "29.3 / 2.6"});
  t.Add("Gated-LSTM-A3C (RGB)", {"31.0 / 12.9", "28.0 / 11.3", "23.0 / 8.4", "19.0 / 6.8", "23.0 / 8.1", "24.8 / 9.5"});
  t.Add("I2A (RGB)", {"42.0 / 16.0", "27.1 / 7.5", "26.3 / 7.4", "29.4 / 10.9", "18.1 / 3.5", "28.6 / 9.1"});
  return t;
}

PaperTable ReversedStopOff() {
  PaperTable t{"tab:reverse (start and target swapped, novel AVD scenes, without stop)", kCategories, {}};
  t.Add("Random Walk", {"26.2 / 8.1", "26.6 / 10.8", "28.1 / 11.7", "32.9 / 11.3", "25.1 / 8.0", "27.8 / 10.0"});
  t.Add("TD-A3C-U", {"26.7 / 7.2", "28.3 / 7.9", "30.1 / 9.9", "28.4 / 10.1", "22.9 / 9.7", "27.3 / 9.0"});
  t.Add("TD-A3C", {"25.3 / 3.9", "29.6 / 7.0", "24.1 / 0.8", "29.3 / 3.8", "24.4 / 2.3", "26.5 / 3.6"});
  t.Add("Gated-LSTM-A3C", {"15.2 / 7.6", "13.5 / 4.3", "8.6 / 3.0", "14.2 / 6.6", "8.3 / 3.0", "12.0 / 4.9"});
  t.Add("I2A", {"37.9 / 12.7", "31.8 / 10.4", "29.9 / 8.4", "29.3 / 8.6", "23.1 / 11.1", "30.4 / 10.2"});
  t.Add("Ours", {"31.3 / 14.9", "37.3 / 20.3", "33.4 / 17.0", "23.2 / 12.3", "36.8 / 17.2", "32.4 / 16.3"});
  return t;
}

PaperTable Semantic() {
  PaperTable t{"tab:semg (semantic labels, AVD test split; success within 5 steps; SR only)",
               {"Couch", "Table", "Refrigerator", "Microwave", "TV", "Avg."}, {}};
  t.Add("TD-Semantic (Object)", {"80.0", "38.0", "68.0", "38.0", "44.0", "53.6"});
  t.Add("Ours (RGB)", {"64.7", "73.7", "61.3", "38.7", "31.3", "53.9"});
  t.Add("Ours (Depth)", {"83.4", "67.4", "57.8", "41.1", "82.0", "66.3"});
  t.Add("Ours (RGBD)", {"73.5", "83.5", "72.1", "41.5", "11.8", "56.4"});
  return t;
}

PaperTable DataEfficiency() {
  PaperTable t{"tab:diffscale (fewer AVD training scenes, without stop; 616,630 / 524,934 / 313,652 / 152,836 samples)",
               {"8 scenes", "6 scenes", "4 scenes", "2 scenes"}, {}};
  t.Add("TD-A3C-U", {"26.0 / 9.5", "25.9 / 8.3", "25.9 / 8.5", "23.4 / 6.9"});
  t.Add("TD-A3C", {"33.4 / 6.1", "32.1 / 5.9", "28.4 / 3.9", "25.9 / 2.8"});
  t.Add("Gated-LSTM-A3C", {"25.1 / 9.4", "24.7 / 8.9", "20.4 / 6.0", "19.3 / 4.8"});
  t.Add("I2A", {"31.4 / 7.1", "29.7 / 6.9", "28.2 / 3.2", "26.1 / 2.5"});
  t.Add("Ours", {"47.9 / 25.8", "47.1 / 24.9", "45.3 / 22.7", "35.1 / 16.9"});
  return t;
}

}  // namespace

const PaperTable* PaperTableFor(const std::string& suite, const std::string& stop) {
  static const std::map<std::string, PaperTable> tables = {{"cross-scene/on", CrossSceneStopOn()},
                                                           {"cross-scene/off", CrossSceneStopOff()},
                                                           {"reversed/off", ReversedStopOff()},
                                                           {"semantic/on", Semantic()},
                                                           {"data-efficiency/off", DataEfficiency()}};
  auto it = tables.find(suite + "/" + stop);
  return it == tables.end() ? nullptr : &it->second;
}

std::string PaperRowName(const std::string& agent) {
  if (agent == "Random Walk") return agent;
  const size_t open = agent.find(" (");
  const std::string base = agent.substr(0, open);
  const std::string inside = open == std::string::npos ? "" : agent.substr(open + 2);
  const bool rgb = inside.rfind("RGB, ", 0) == 0, rgbd = inside.rfind("RGB-D, ", 0) == 0;
  if (base == "NeoNav-Semantic") return rgb ? "Ours (RGB)" : rgbd ? "Ours (RGBD)" : "Ours (Depth)";
  if (base == "TD-Semantic") return inside.rfind("masks, ", 0) == 0 ? "TD-Semantic (Object)" : "";
  std::string row;
  if (base.rfind("NeoNav", 0) == 0)
    row = "Ours" + base.substr(6);
  else if (base == "TD-A3C" || base == "TD-A3C-U" || base == "Gated-LSTM-A3C" || base == "I2A")
    row = base;
  else
    return "";
  if (rgb) return row + " (RGB)";
  if (rgbd) return row + " (RGBD)";
  return inside.find(',') == std::string::npos ? row : "";  // another input (K=1 baselines) has no paper row
}

}  // namespace mjnav::study
