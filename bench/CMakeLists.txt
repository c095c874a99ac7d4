# On-demand benchmark programs (not tests); see docs/benchmarks.md.
