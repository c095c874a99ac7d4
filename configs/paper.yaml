# The paper's study (Jiang et al., AAAI 2023 workshop) on lithe's default physics simulator:
# the seven activities trained from scratch (ppo with Stable-Baselines3's defaults on the
# `hashing` encoder, 512 episodes x 3 runs: the paper's Table 1), the two activities whose
# scratch learners succeed used as sources, each transferred to the six others (160 episodes,
# 3 seeds, against a scratch baseline on every target with the same seeds), the language
# similarity of the descriptions under `wordnet` and `hashing`, and the analysis: transfer ratio,
# jump-start and forgetting per pair with bootstrap confidence intervals, their correlation with
# similarity, and source selection. Wall time on the 2-core machine: docs/benchmarks.md.
#
#   build/release/bin/lithe run configs/paper.yaml            # results/paper/report.html
lithe: 1
name: paper
seed: 0
study: paper
activities:
  - storing_food
  - cleaning_kitchen_cupboard
  - putting_away_Halloween_decorations
  - collect_misplaced_items
  - putting_dishes_away_after_cleaning
  - locking_every_window
  - cleaning_microwave_oven
encoder: {name: hashing}
learner: {name: ppo}
train: {episodes: 512, runs: 3}
transfer:
  sources: [locking_every_window, cleaning_microwave_oven]
  episodes: 160
  windows: [80, 160]
  seeds: 3
encoders:
  - {name: wordnet}
  - {name: hashing}
