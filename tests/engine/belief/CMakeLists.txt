sherlock_test(belief_test
              SOURCES belief_state_test.cc frame_filter_test.cc expert_reliability_test.cc
                      belief_options_test.cc fusion_evaluation_test.cc
              LIBS sherlock::belief yaml-cpp)
# Forks children and SIGKILLs them: its own target so that sanitizer stages can treat it apart.
sherlock_test(belief_store_test SOURCES belief_store_test.cc LIBS sherlock::belief)
# The paper's four episodes at a reduced frame rate, filters on and off (the full ones: `sherlock
# episodes`). release_only (issue 10 decided it): the release stage ran its eight episode runs in
# 88 s of test time (9, 15, 20, 25 objects: 14, 16, 22, 37 s); the ASan stage's pipeline is about
# nine times slower (paper_episodes_test, one of those runs, took 63 s there), so the table
# would add about 13 min of test time, 6-7 min of the stage at -j2 with its 25-object episode
# alone over 5 min, to a CI run of 43 min of 60 on a shared 2-core machine. The ASan stage runs
# paper_episodes_test instead (the 9-object episode, filters on, scored one to one): the same
# pipeline, belief-state filters and scoring code, on fewer objects; filters off takes the
# filters' code out, which belief_test's filter tests cover under ASan.
sherlock_test(paper_episodes_table_test SOURCES paper_episodes_table_test.cc
              LIBS sherlock::belief sherlock::annotators LABELS release_only)
sherlock_test(paper_episodes_test SOURCES paper_episodes_test.cc
              LIBS sherlock::belief sherlock::annotators LABELS slow)
# Fusion scored on the paper episodes of held-out seeds with the shipped reliabilities
# (config/reliabilities.yaml, learned by `sherlock fusion --learn` on seeds 1-8).
sherlock_test(fusion_episodes_test SOURCES fusion_episodes_test.cc
              LIBS sherlock::belief sherlock::annotators LABELS slow)
# Classifier votes fused by their confidence with the other experts' class evidence (issue 9).
sherlock_test(classifier_fusion_test SOURCES classifier_fusion_test.cc LIBS sherlock::belief)
