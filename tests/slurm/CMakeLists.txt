# tools/slurm on a real one-node Slurm cluster that the script starts and stops itself (munged,
# slurmctld, slurmd from Debian's packages; cmake/install-deps.sh). Serial: it runs array tasks on
# every core, and its daemons are best not doubled.
add_test(NAME Slurm.ArrayRenderAndJoinMatchOneMachine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:sketchform>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.ArrayRenderAndJoinMatchOneMachine PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
