"""eros from Python: the batch evaluation server as a client (eros.client), the events and
trace readers (eros.io), the plots (eros.plots), the 3D viewer and the dashboard
(eros.viewer), the experiments (eros.experiments) and the reports (eros.reports).
docs/python.md says what each room holds and how to install the package."""

__version__ = "0.1.0"
