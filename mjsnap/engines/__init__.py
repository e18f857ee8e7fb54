"""Engines: what computes a run.  Each engine is one folder and returns an ``recording.EngineRun``."""
