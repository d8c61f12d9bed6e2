sherlock_test(belief_test
              SOURCES belief_state_test.cc frame_filter_test.cc expert_reliability_test.cc
                      belief_options_test.cc fusion_evaluation_test.cc
              LIBS sherlock::belief yaml-cpp)
# Forks children and SIGKILLs them: its own target so that sanitizer stages can treat it apart.
sherlock_test(belief_store_test SOURCES belief_store_test.cc LIBS sherlock::belief)
# The paper's four episodes at a reduced frame rate, filters on and off (the full ones: `sherlock
# episodes`). release_only: eight episode runs through the PCL pipeline take about 5 minutes in
# the release build on the 2-core CI machine and several times that under ASan, past the CI
# budget; the ASan stage runs paper_episodes_test (the 9-object episode, filters on) instead.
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
