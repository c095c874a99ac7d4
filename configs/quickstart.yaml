# The quick start: a small transfer study, the paper's study in miniature (configs/paper.yaml is
# the full one). Two source activities are trained from scratch with ppo, the better run of each
# becomes its source policy, each source is transferred to the other activities (and a scratch
# learner trains on every target with the same seeds), and the report compares them: transfer
# ratio, jump-start and forgetting with confidence intervals, the similarity of the activities'
# descriptions, and whether similarity predicted transfer. Every file and figure the full study
# writes, in about a minute, in the symbolic simulator (the physics one, simbody, is the default
# of configs/paper.yaml).
lithe: 1
name: quickstart
seed: 0
study: transfer
activities:
  - locking_every_window
  - cleaning_microwave_oven
  - storing_food
  - collect_misplaced_items
simulator: {name: symbolic}
encoder: {name: hashing, dim: 512}
learner: {name: ppo, n_steps: 256}
train: {episodes: 100, runs: 2}
transfer:
  sources: [locking_every_window, cleaning_microwave_oven]
  episodes: 60
  windows: [30, 60]
  seeds: 2
encoders:
  - {name: hashing}
  - {name: wordnet}
analysis: {resamples: 2000}
