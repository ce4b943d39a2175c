// navgraph.json (NavGraph::FromJson): every transition of an accepted graph stays in range,
// every node is found at its lattice cell, and the graph reads back as written.

#include "core/nav_graph.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using mjnav::NavGraph;
  using mjnav::fuzz::Require;
  mjnav::fuzz::ReadOrRefuse([&] {
    const mjnav::Json j = mjnav::ParseJson(mjnav::fuzz::Text(data, size), "navgraph.json");
    const NavGraph g = NavGraph::FromJson(mjnav::JsonField(j, "navgraph.json"));
    for (int n = 0; n < g.num_nodes(); ++n) {
      Require(g.FindNode(g.nodes()[size_t(n)].i, g.nodes()[size_t(n)].j) == n, "FindNode finds each node");
      g.NodePosition(n);
    }
    for (int s = 0; s < g.num_states(); ++s)
      for (int a = 0; a < mjnav::kNumActions; ++a) {
        const int next = g.Next(s, a);
        Require(next >= -1 && next < g.num_states(), "Next stays in range");
        Require(g.Step(s, a) >= 0 && g.Step(s, a) < g.num_states(), "Step stays in range");
      }
    const std::string written = g.ToJson().dump();
    const mjnav::Json again = mjnav::ParseJson(written, "written.json");
    Require(NavGraph::FromJson(mjnav::JsonField(again, "written.json")).ToJson().dump() == written,
            "navgraph.json reads back as written");
  });
  return 0;
}
