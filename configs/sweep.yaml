# A sweep (docs/specs.md, "Sweeps"): a small transfer study tried under 4 settings, the grid of
# the learner's learning rate (its scratch runs, the sources') and the fine-tuning's learning
# rate (the transfer variant's init_from option, docs/ppo.md). Each setting is a study of its
# own in results/sweep/settings/setting_<k>/; results/sweep/report.md names the best setting per
# activity with its spread over the seeds. About 10 seconds in the symbolic simulator.
lithe: 1
name: sweep
study: transfer
activities: [locking_every_window, cleaning_microwave_oven]
simulator: {name: symbolic}
encoder: {name: hashing, dim: 256}
learner: {name: ppo, n_steps: 128}
train: {episodes: 40, runs: 2}
transfer:
  sources: [locking_every_window]
  targets: [cleaning_microwave_oven]
  episodes: 30
  windows: [30]
  seeds: 2
  variants:
    paper: {learning_rate: 0.0}
analysis: {resamples: 1000}
sweep:
  mode: grid
  keys:
    learner.learning_rate: [0.0003, 0.001]
    transfer.variants.paper.learning_rate: [0.0, 0.0001]
