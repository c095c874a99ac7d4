# The paper's study (Jiang et al., AAAI 2023 workshop) as the paper ran it, on lithe's default
# physics simulator: the seven activities trained from scratch (ppo with Stable-Baselines3's
# defaults, unmasked, 512 episodes x 3 runs, the best run is the source policy: Table 1); every
# one of the seven as a source and the five hard ones as targets ("window and microwave ... are
# only used as source tasks but not target tasks": 7 x 5 matrices, 30 pairs), 160 episodes per
# transfer, 3 seeds, against a scratch baseline on every target with the same seeds; windows 80
# and 160 (Figs. 3 and 4); the language similarity of the descriptions; and the analysis:
# transfer ratio, jump-start and forgetting per pair with bootstrap confidence intervals, their
# correlation with similarity, and source selection. Wall time on the 2-core machine:
# docs/benchmarks.md. lithe's improvements over this rule are configs/lithe.yaml.
#
#   build/release/bin/lithe run configs/paper.yaml            # results/paper/report.html
#
# The shipped encoders stand in for the paper's pre-trained ones, which cannot be downloaded on
# lithe's build machines: `hashing` for the policy's DistilBERT, `wordnet` and `hashing` for the
# similarity's SimCSE. With the checkpoints (docs/encoders.md, "bert", says where to get them
# and what a folder must hold) the paper's exact encoders are these lines instead of the
# `encoder:` and `encoders:` blocks below:
#
#   encoder: {name: bert, checkpoint: /path/to/distilbert-base-uncased}
#   encoders:
#     - {name: bert, label: simcse, checkpoint: /path/to/sup-simcse-bert-base-uncased}
#     - {name: wordnet}
#
# A DistilBERT policy runs its forward pass on every distinct state text: about 2 hours on the
# 2-core machine with `precision: int8`, 6 in fp32. With `text_unit: sentence` in the encoder's
# line it reads each fact on its own and a state as the mean of its facts' vectors (another
# representation: docs/encoders.md), once per distinct fact: minutes. docs/benchmarks.md, "A
# bert policy encoder", has both figures.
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
  sources:
    - storing_food
    - cleaning_kitchen_cupboard
    - putting_away_Halloween_decorations
    - collect_misplaced_items
    - putting_dishes_away_after_cleaning
    - locking_every_window
    - cleaning_microwave_oven
  targets:
    - storing_food
    - cleaning_kitchen_cupboard
    - putting_away_Halloween_decorations
    - collect_misplaced_items
    - putting_dishes_away_after_cleaning
  episodes: 160
  windows: [80, 160]
  seeds: 3
encoders:
  - {name: wordnet}
  - {name: hashing}
