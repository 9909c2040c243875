"""matplotlib for files: the Agg backend, so that plots are drawn without a display. Imported
only by the tools that draw, so that the others run without matplotlib."""


def pyplot():
    """matplotlib.pyplot on the Agg backend (PNG files, no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
