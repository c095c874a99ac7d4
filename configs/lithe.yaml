# The paper's study (configs/paper.yaml: the same seven activities, 7 sources x 5 targets,
# 512 x 3 scratch, 160 episodes, windows 80 and 160, 3 seeds, the same encoders) with lithe's
# improvements over the paper's setting, so the report shows what each buys:
#
# - in the learner block, for every run (the source policies depend on them, so they cannot be
#   transfer variants; docs/specs.md): `use_mask: true`, the simulator's action mask on both
#   heads (docs/ppo.md; the paper's learner is unmasked), and `object_head: name`, the object
#   logits scored from the objects' names so the whole actor transfers between activities
#   instead of a freshly initialised object head. What the two buy together is this study's
#   Table 1 and matrices beside results/paper's (the same seeds and pairs).
# - as transfer variants against the paper's rule (`paper: {}`: every weight copied but the
#   actor's output heads), the forgetting remedies of docs/ppo.md ("Transfer"): `keep_head`
#   also copies the primitive head; `frozen` keeps the copied trunk fixed for the first 2
#   updates (a linear probe, then fine-tuning; 160 episodes are about 5 updates of ppo's 2,048
#   steps); `anchored` trains only the critic for the first update and pulls the primitive
#   head towards the source's with a KL penalty that decays by 0.8 an update.
#   The report's "probability of improvement" table compares each with `paper` per window.
#
#   build/release/bin/lithe run configs/lithe.yaml            # results/lithe/report.html
lithe: 1
name: lithe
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
learner: {name: ppo, use_mask: true, object_head: name}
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
  variants:
    paper: {}
    keep_head: {keep_primitive_head: true}
    frozen: {freeze_trunk_updates: 2}
    anchored: {critic_warmup_updates: 1, kl_to_source: 0.1, kl_decay: 0.8}
encoders:
  - {name: wordnet}
  - {name: hashing}
