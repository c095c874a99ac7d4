# The learning gap of issue 21 (docs/findings.md, "The learning gap"): the paper's learner from
# scratch (ppo with Stable-Baselines3's defaults, unmasked, hashing, 512 episodes x 3 runs, as
# configs/paper.yaml) on the four activities where lithe's scratch rewards fall short of the
# paper's Table 1, traced step by step:
#
#   build/release/bin/lithe run configs/learning_gap.yaml --trace --out results/gap
#   scripts/learning_gap.py results/gap --activity cleaning_microwave_oven \
#       --watch '+soaked(rag_1)' --watch '-stained(microwave_1)' --try 'TOGGLE_ON sink_1'
#
# The comparisons of docs/findings.md change one setting with --set: learner.use_mask=true,
# learner.action_head=joint, learner.name=random (with learner.use_mask=false).
lithe: 1
name: learning_gap
seed: 0
study: scratch
activities:
  - cleaning_microwave_oven
  - locking_every_window
  - putting_away_Halloween_decorations
  - putting_dishes_away_after_cleaning
encoder: {name: hashing}
learner: {name: ppo}
train: {episodes: 512, runs: 3}
