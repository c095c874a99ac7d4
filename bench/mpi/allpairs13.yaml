# 546 runs over 13 activities, every ordered pair: the MPI speed-up study of docs/benchmarks.md
# ("MPI: 2 ranks against 1 process"). Its runs are tiny (16 and 8 episodes); allpairs13_80.yaml
# has the same runs at budgets near the all-pairs study's.
lithe: 1
name: allpairs13
study: paper
activities:
  select: [locking_every_window, cleaning_microwave_oven, storing_food, sorting_mail,
           cleaning_shoes, installing_a_printer, locking_every_door, opening_packages,
           installing_a_modem, installing_a_scanner, installing_a_fax_machine,
           watering_houseplants, setting_mousetraps]
simulator: {name: symbolic}
encoder: {name: hashing}
learner: {name: ppo}
train: {episodes: 16, runs: 3}
transfer: {sources: all, targets: all, episodes: 8, windows: [8], seeds: 3}
encoders: [{name: wordnet}, {name: hashing}]
analysis: {head_episodes: 2}
threads: 1
