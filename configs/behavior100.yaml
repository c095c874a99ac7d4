# Beyond the paper: transfer between every ordered pair of the BEHAVIOR-100 activities lithe can
# run (issue 26). A screening scratch phase trains every runnable activity from scratch (ppo with
# Stable-Baselines3's defaults, unmasked, 512 episodes x 3 runs; the best run is the source
# policy), then every activity is a source and every one that scratch does not already solve (its
# final reward, averaged over its 3 scratch runs, below 150 of the 200 a solved episode earns) a
# target: 160 episodes per transfer, 3 seeds, against a scratch baseline per target and seed;
# windows 80 and 160; the paper's transfer rule; the language similarity of the descriptions under
# every encoder lithe ships that needs no download (wordnet, hashing; bert needs a checkpoint:
# docs/encoders.md). Which activities run is decided by the household world model
# (`activities: all`): the ones it cannot host or proves unsolvable are left out and listed with
# their reasons in excluded.csv and results.json (docs/specs.md, "Activity sets by rule").
#
#   build/release/bin/lithe validate configs/behavior100.yaml   # the plan: up to 26226 runs
#   nice -n 19 build/release/bin/lithe run configs/behavior100.yaml   # results/behavior100
#
# Its cost on the 2-core machine and on a cluster: docs/benchmarks.md, docs/cluster.md. It resumes
# where it stopped (the same command again), so it may span several sittings.
#
# The masked variant (the learner sees which actions are executable), into its own folder:
#
#   lithe run configs/behavior100.yaml --set learner.use_mask=true --set name=behavior100_masked
#
# The cluster version is the same spec on the physical simulator, over MPI ranks
# (docs/cluster.md has the cost model and a Slurm script):
#
#   mpirun -np 64 lithe run configs/behavior100.yaml --set simulator.name=simbody \
#     --set name=behavior100_simbody --set threads=1
lithe: 1
name: behavior100
seed: 0
study: paper
# Every activity the catalog serves that the world can run; setting_the_breakfast_table is the
# breakfast plugin's example activity, not one of BEHAVIOR-100.
activities: {select: all, exclude: [setting_the_breakfast_table]}
simulator: {name: symbolic}
encoder: {name: hashing}
learner: {name: ppo}
train: {episodes: 512, runs: 3}
transfer:
  sources: all
  targets: {learned_below: 150}
  episodes: 160
  windows: [80, 160]
  seeds: 3
encoders:
  - {name: wordnet}
  - {name: hashing}
# The transfer ratio's zero: the paper's -64 (64 invalid actions) is not the lowest reward of
# every activity, since undoing a subgoal the start state satisfied costs reward too (in the
# real run 11% of the episodes fell below -64, 12 targets' baselines had no positive area and so
# no ratio). -max_steps - reward_scale = -264 bounds every activity (docs/findings.md).
analysis: {reward_floor: -264}
