"""The batch layer: sweep grids, executors (in process, process pool, Dask), and the sweep itself."""
