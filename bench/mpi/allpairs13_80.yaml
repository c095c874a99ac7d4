# allpairs13.yaml with runs of realistic length (128-episode scratch, 80-episode transfer):
# the MPI speed-up study of docs/benchmarks.md ("MPI: 2 ranks against 1 process").
lithe: 1
name: allpairs13_80
study: paper
activities:
  select: [locking_every_window, cleaning_microwave_oven, storing_food, sorting_mail,
           cleaning_shoes, installing_a_printer, locking_every_door, opening_packages,
           installing_a_modem, installing_a_scanner, installing_a_fax_machine,
           watering_houseplants, setting_mousetraps]
simulator: {name: symbolic}
encoder: {name: hashing}
learner: {name: ppo}
train: {episodes: 128, runs: 3}
transfer: {sources: all, targets: all, episodes: 80, windows: [40, 80], seeds: 3}
encoders: [{name: wordnet}, {name: hashing}]
analysis: {head_episodes: 10}
threads: 1
