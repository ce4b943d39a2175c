# Each case: NAME, the pattern stderr must show, then the mjnav arguments. The checker
# requires a non-zero exit, the pattern, and no output folder left behind.
set(MJNAV_CLI_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
function(mjnav_cli_failure name pattern)
  add_test(NAME cli.${name}
           COMMAND bash ${MJNAV_CLI_CHECK} "${pattern}" $<TARGET_FILE:mjnav> ${ARGN})
endfunction()

set(OUT ${CMAKE_BINARY_DIR}/cli_test_out)
mjnav_cli_failure(cell_out_of_range "--cell" scenes generate --out ${OUT}/cell --cell 0.6)
mjnav_cli_failure(views_not_allowed "--views" scenes generate --out ${OUT}/views --views 5)
mjnav_cli_failure(count_zero "--count" scenes generate --out ${OUT}/count --count 0)
mjnav_cli_failure(rooms_out_of_range "--rooms 2:9" scenes generate --out ${OUT}/rooms --rooms 2:9)
mjnav_cli_failure(generate_bad_style "--style: brutalist not in {realistic,flat}" scenes generate --out ${OUT}/style --style brutalist)
mjnav_cli_failure(unwritable_out "--out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/x: cannot create directory"
                  scenes generate --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/x --catalog primitives)
mjnav_cli_failure(unknown_catalog "--catalog /nonexistent" catalog list --catalog /nonexistent)
mjnav_cli_failure(missing_scene "/nonexistent: not a scene folder" scenes info /nonexistent)
mjnav_cli_failure(info_not_a_scene "fixtures/no_scene_xml: not a scene folder (no scene.json" scenes info ${OUT}/fixtures/no_scene_xml)
mjnav_cli_failure(unknown_category "--category Spaceship" catalog list --category Spaceship)

add_test(NAME cli.generate_resume_same_bytes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_resume.sh $<TARGET_FILE:mjnav> ${OUT}/resume)

# Rendering and datasets from the command line.
file(MAKE_DIRECTORY ${OUT}/fixtures/no_scene_xml)
file(WRITE ${OUT}/fixtures/not_hdf5.h5 "this is not an HDF5 file\n")
mjnav_cli_failure(render_size_zero "--size" render ${OUT}/fixtures/no_scene_xml --out ${OUT}/r0 --size 0)
mjnav_cli_failure(render_size_5000 "--size" render ${OUT}/fixtures/no_scene_xml --out ${OUT}/r1 --size 5000)
mjnav_cli_failure(render_unknown_modality "--modalities: unknown modality 'normals'"
                  render ${OUT}/fixtures/no_scene_xml --out ${OUT}/r2 --modalities rgb,normals)
mjnav_cli_failure(render_no_scene_xml "no_scene_xml: no scene.xml" render ${OUT}/fixtures/no_scene_xml --out ${OUT}/r3)
mjnav_cli_failure(render_bad_shard "--shard 2/2" render ${OUT}/fixtures/no_scene_xml --out ${OUT}/r4 --shard 2/2)
mjnav_cli_failure(dataset_info_not_hdf5 "not_hdf5.h5: not an HDF5 file" dataset info ${OUT}/fixtures/not_hdf5.h5)
mjnav_cli_failure(export_not_hdf5 "not_hdf5.h5: not an HDF5 file"
                  export ${OUT}/fixtures/not_hdf5.h5 --format avd --out ${OUT}/e0)
mjnav_cli_failure(import_avd_not_a_scan "no_scene_xml: no annotations.json"
                  scenes import-avd ${OUT}/fixtures/no_scene_xml --out ${OUT}/i0)
# The bad-input corpus (docs/RELIABILITY.md): every reader and command, 350+ cases.
add_test(NAME cli.bad_input_corpus
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/corpus/corpus.py $<TARGET_FILE:mjnav> ${OUT}/corpus)
set_tests_properties(cli.bad_input_corpus PROPERTIES TIMEOUT 1800)
add_test(NAME cli.train_reproducible
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_reproducible.sh $<TARGET_FILE:mjnav> ${OUT}/reproducible)
add_test(NAME cli.render_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_pipeline.sh $<TARGET_FILE:mjnav> ${OUT}/pipeline ${PROJECT_SOURCE_DIR})
# AVD scans as AVD ships them in, and the export read by AVD's own loading logic (Python copies).
add_test(NAME cli.avd_formats
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/avd_formats.py $<TARGET_FILE:mjnav> ${OUT}/avd_formats)
# THOR-h5 and Habitat exports read by copies of Zhu et al.'s and habitat-lab's readers; glTF.
add_test(NAME cli.thor_habitat
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/thor_habitat.py $<TARGET_FILE:mjnav> ${OUT}/thor_habitat)
# dataset info against h5py: states, images, the share of depth pixels with no return.
add_test(NAME cli.dataset_info
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dataset_info.py $<TARGET_FILE:mjnav> ${OUT}/dataset_info)
# Bring your own agent: TorchScript modules written by PyTorch (python3-torch) scored by bench.
add_test(NAME cli.torchscript_agent
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/torchscript_agent.py $<TARGET_FILE:mjnav> ${OUT}/torchscript
                 ${PROJECT_SOURCE_DIR}/README.md)
# scenes import on assimp's own test models: the furnished two-storey IFC house, glTF.
add_test(NAME cli.mesh_import
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mesh_import.py $<TARGET_FILE:mjnav> ${OUT}/mesh_import)
# Every writer on a full disk (a small tmpfs; needs root, else skipped): one clear line, no
# partial file, and a rerun after freeing space gives the reference bytes.
add_test(NAME cli.full_disk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.py $<TARGET_FILE:mjnav> ${OUT}/full_disk)
set_tests_properties(cli.full_disk PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77)
add_test(NAME cli.html_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/html_report.py $<TARGET_FILE:mjnav> ${OUT}/html_report)
add_test(NAME cli.readme_flags
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_flags.py $<TARGET_FILE:mjnav> ${PROJECT_SOURCE_DIR}/README.md)
# mjnav study on studies/tiny.json: bad study files, the tables, kill -9 during training and --resume.
add_test(NAME cli.study
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study.py $<TARGET_FILE:mjnav> ${OUT}/study
                 ${PROJECT_SOURCE_DIR}/studies/tiny.json)
set_tests_properties(cli.study PROPERTIES TIMEOUT 1800)
mjnav_cli_failure(study_missing_file "/nonexistent/study.json: no such study file"
                  study /nonexistent/study.json --out ${OUT}/study_missing)
mjnav_cli_failure(study_no_out "--out: required (the study folder)" study ${PROJECT_SOURCE_DIR}/studies/tiny.json)
mjnav_cli_failure(study_shard_past_end "--shard 2/2: expected I/N" study ${PROJECT_SOURCE_DIR}/studies/tiny.json
                  --out ${OUT}/study_shard --shard 2/2)
mjnav_cli_failure(study_unknown_job "--only-job: '99' is neither a job number (1 to 10"
                  study ${PROJECT_SOURCE_DIR}/studies/tiny.json --out ${OUT}/study_job --only-job 99)
mjnav_cli_failure(study_job_reads_undone "--only-job 2: render the scenes reads generate 3 scenes"
                  study ${PROJECT_SOURCE_DIR}/studies/tiny.json --out ${OUT}/study_job_deps --only-job 2)
mjnav_cli_failure(study_sbatch_without_slurm "--sbatch: only with --slurm"
                  study ${PROJECT_SOURCE_DIR}/studies/tiny.json --out ${OUT}/study_sbatch --sbatch --time=1:00)
mjnav_cli_failure(study_slurm_and_shard "--shard excludes --slurm"
                  study ${PROJECT_SOURCE_DIR}/studies/tiny.json --out ${OUT}/study_slurm_shard --slurm --shard 0/2)
# Scale-out without a cluster: bench --shard I/N (and from Slurm's array variables) merged equals
# the unsharded bench byte for byte; sharded generate and render; bad shards and merges refused.
add_test(NAME cli.bench_shards
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_shards.py $<TARGET_FILE:mjnav> ${OUT}/bench_shards)
set_tests_properties(cli.bench_shards PROPERTIES TIMEOUT 900)
# Data-parallel training on ranks started by hand (RANK/WORLD_SIZE/MASTER_ADDR/MASTER_PORT, Gloo over
# loopback): 2 ranks equal 1 within float tolerance, a killed rank, --resume, and the refusals.
add_test(NAME cli.distributed_train
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/distributed_train.py $<TARGET_FILE:mjnav> ${OUT}/distributed_train)
set_tests_properties(cli.distributed_train PROPERTIES TIMEOUT 900)
# A real single-node Slurm (slurm-wlm + munge, started in a temp folder and stopped by pid): an
# sbatch array of generate and render equal to one process, srun -n 2 train equal to one rank, a
# sharded bench array merged by a dependent job equal to the unsharded bench. Needs root (else skipped).
add_test(NAME cli.slurm
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm.py $<TARGET_FILE:mjnav> ${OUT}/slurm)
set_tests_properties(cli.slurm PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77)
# The registry of learned agents in train's and bench's --help; unknown agents refused.
add_test(NAME cli.agent_help
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/agent_help.py $<TARGET_FILE:mjnav>)
# Agents that know they have arrived: the memorisation gate (NeoNav stops on its own training
# targets), the goal checker's probe on new targets against the feature-distance rule, refusals.
add_test(NAME cli.stop_probe
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stop_probe.py $<TARGET_FILE:mjnav> ${OUT}/stop_probe)
# About 7 min alone; beside the corpus (its own 2 jobs) it passed 20 min, so it is registered
# last (ctest starts it after the corpus) and has a wide timeout.
set_tests_properties(cli.stop_probe PROPERTIES TIMEOUT 2400)
