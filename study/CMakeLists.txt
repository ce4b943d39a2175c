# mjnav study: study files, the plan of jobs, running them as child processes, and the tables
# beside the paper's. No torch: the jobs are mjnav commands.
add_library(mjnav_study
  job_runner.cpp
  slurm_submit.cpp
  paper_numbers.cpp
  bench_scores.cpp
  study_claims.cpp
  study_plan.cpp
  study_report.cpp
  study_run.cpp
  study_spec.cpp
)
add_library(mjnav::study ALIAS mjnav_study)
target_link_libraries(mjnav_study PUBLIC mjnav::core PRIVATE mjnav::results mjnav::benchmark mjnav::dataset mjnav::scenes)
