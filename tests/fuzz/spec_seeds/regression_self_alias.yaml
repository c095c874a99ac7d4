lithe: 1
name: a
seed: 3
activities: [locking_every_window]
simulator: {name: symbolic}
encoder: {name: hashing, dim: 32}
learner: {name: random}
train: {episodes: 2, runs: 2}
extra: &x [1, *x]
