# Tables, curves, trajectory maps and reports of benchmark runs. The folder also
# holds the demo's outputs: results/latest/ (ignored by git) and results/reference/.
add_library(mjnav_results
  bench_folder.cpp
  bench_merge.cpp
  bench_outputs.cpp
  bench_run.cpp
  bench_shard.cpp
  curves.cpp
  html_report.cpp
  report.cpp
  svg_plot.cpp
  tables.cpp
  training_curves.cpp
  trajectory_map.cpp
)
add_library(mjnav::results ALIAS mjnav_results)
target_link_libraries(mjnav_results PUBLIC mjnav::benchmark mjnav::core PRIVATE mjnav::scenes)
