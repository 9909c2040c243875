"""The live dashboard of `eros evolve` runs: the events files followed (follower), each run's
best replayed in the background (replayer), the state the page polls (state), HTTP (web),
and the command (app). docs/viewer.md."""
