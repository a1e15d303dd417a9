"""flexarm core library: robot models, tasks, problem formulations, FE model, result store, runner."""

__version__ = "0.1.0"
