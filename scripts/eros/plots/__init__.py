"""The plots: Fig. 8 from events (fitness), Figs. 9-13 from a trace (episode), the gait's
numbers from a trace (gait_metrics), and matplotlib on Agg (mpl)."""
