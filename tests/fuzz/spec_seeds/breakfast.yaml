lithe: 1
name: b
activity: {name: breakfast}
simulator: {name: symbolic}
encoder: {name: hashing}
learner: {name: random}
train: {steps: 10}
