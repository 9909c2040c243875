"""The reports: tools that only read files eros wrote (events, traces, summaries, benchmark
lines) and summarise them (REPORT.md, the evolution summary, the benchmark summary, the
algorithm race)."""
