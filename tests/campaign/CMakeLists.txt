# Campaigns beyond one process: --shard and the merge (and its HTML page), GNU parallel (local,
# --sshlogin ':' and through a real sshd), and a Slurm job array on a one-node cluster started
# for the test (skipped with the reason where the daemons cannot run; a failure under CI=true /
# DC_REQUIRE_ALL=1, tests/skip_or_fail.sh).
set(SITL $<TARGET_FILE:dronecourse-sitl>)
add_test(NAME campaign.shard_merge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge.sh ${PROJECT_SOURCE_DIR} ${SITL})
add_test(NAME campaign.slurm_array
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh ${PROJECT_SOURCE_DIR} ${SITL})
# The merge step's campaign page (--html), in headless Chromium; campaign.sh --sshlogin through
# an sshd of the test's own on 127.0.0.1.
add_test(NAME campaign.merged_page
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/merged_page.sh ${PROJECT_SOURCE_DIR} ${SITL})
add_test(NAME campaign.sshlogin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sshlogin.sh ${PROJECT_SOURCE_DIR} ${SITL})
set_tests_properties(campaign.shard_merge campaign.slurm_array campaign.merged_page campaign.sshlogin
                     PROPERTIES LABELS sim SKIP_RETURN_CODE 77 TIMEOUT 180)

set(EXPECT ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh)
add_test(NAME campaign.usage.shard_range COMMAND ${EXPECT} 2 "--shard takes K/N with 1 <= K <= N, not '3/2'" --
         ${SITL} --batch 4 --shard 3/2)
add_test(NAME campaign.usage.shard_zero COMMAND ${EXPECT} 2 "--shard takes K/N with 1 <= K <= N, not '0/2'" --
         ${SITL} --batch 4 --shard 0/2)
set_tests_properties(campaign.usage.shard_range campaign.usage.shard_zero PROPERTIES LABELS sim)
