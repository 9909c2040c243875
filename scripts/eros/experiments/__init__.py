"""The experiments: tools that run many episodes or evolutions through the eros binary and
write tables, JSON and figures (battery, sweep, landscape, terrain survey, physics, SLS,
balance search, benchmarks on MPI). Each module is one tool with its main()."""
