"""The analysis layer: slip events and modes (classify), the typed run result, the theory at a point, comparison."""
