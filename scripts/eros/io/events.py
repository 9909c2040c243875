"""What the plots and the dashboard read from an `eros evolve` run event: its genes with their
ranges, its fitness weights, and Fig. 8's stability and speed parts of a fitness
(docs/events.md)."""


def run_genes(run_event):
    """[(name, min, max)] of a run event: its `genes`, or S1..S7 in the episode's gene range
    (files from before the run event named them)."""
    if "genes" in run_event:
        return [(g["name"], g["min"], g["max"]) for g in run_event["genes"]]
    r = run_event["settings"]["episode"]["genes"]
    return [(f"S{i}", r["min"], r["max"]) for i in range(1, 8)]


def fitness_weights(run_event):
    """(ε1, ε2, ε3) of a run event's episode fitness (Eq. 10)."""
    f = run_event["settings"]["episode"]["fitness"]
    return float(f["epsilon_pitch"]), float(f["epsilon_roll"]), float(f["epsilon_velocity"])


def fig8_parts(weights, fitness):
    """Fig. 8's (stability, speed) parts of a fitness: ε1·σ̄_pitch + ε2·σ̄_roll and ε3·v̄′."""
    e1, e2, e3 = weights
    return (e1 * float(fitness["tilt_pitch"]) + e2 * float(fitness["tilt_roll"]),
            e3 * float(fitness["velocity_shortfall"]))
