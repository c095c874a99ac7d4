# The quick start: the uniformly random baseline on the paper's seven activities, in the
# default physics simulator (simbody). It is the floor the paper's Table 1 should be read
# against: a policy that learns nothing, whose actions are mostly not executable (-1 each).
# About a minute on one core; `--set simulator.name=symbolic` runs the same study in the
# symbolic world in under a second.
lithe: 1
name: quickstart
seed: 0
study: scratch
activities:
  - storing_food
  - cleaning_kitchen_cupboard
  - putting_away_Halloween_decorations
  - collect_misplaced_items
  - putting_dishes_away_after_cleaning
  - locking_every_window
  - cleaning_microwave_oven
encoder: {name: hashing, dim: 512}
learner: {name: random}
train: {episodes: 512, runs: 3}
